// The `weave` command line (runCommandLine, what main() calls): the input is the argument
// list, one argument per line. Every sub-command's options are parsed and checked; the
// actions that need no device and write no file run (`plan`, `pattern info`), the others stop
// after parsing. Any exit status is fine; a crash, a hang or an escaped exception is not.
#include <iostream>
#include <sstream>
#include <vector>

#include "cli_app.hpp"
#include "fuzz_target.hpp"

namespace {

std::ostream& nullStream() {
    static std::ostream null(nullptr); // badbit: writes go nowhere
    return null;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    constexpr std::size_t kMaxArguments = 64;
    std::vector<std::string> words{"weave"};
    std::string_view rest = weave::fuzz::asText(data, size);
    while (!rest.empty() && words.size() < kMaxArguments) {
        const std::size_t end = rest.find('\n');
        words.emplace_back(rest.substr(0, end));
        rest = end == std::string_view::npos ? std::string_view{} : rest.substr(end + 1);
    }
    std::vector<const char*> argv;
    for (const std::string& w : words) argv.push_back(w.c_str());
    // plan prints its JSON on stdout; keep the fuzzer's output readable.
    std::streambuf* const out = std::cout.rdbuf(nullptr);
    std::cout.clear();
    weave::cli::runCommandLine(
        int(argv.size()), argv.data(), nullStream(),
        [](const CLI::App& cmd) { return cmd.get_name() == "plan" || cmd.get_name() == "info"; });
    std::cout.rdbuf(out);
    std::cout.clear();
    return 0;
}
