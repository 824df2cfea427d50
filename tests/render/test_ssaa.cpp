// ssaa against the exact area coverage of the flat `triangles` scene: the error must shrink
// with the sample count and be small at 64 spp.
#include <algorithm>
#include <cmath>
#include <numeric>

#include <catch2/catch.hpp>

#include "forward_test_util.hpp"
#include "weave/scene/builtin_scenes.hpp"

using namespace weave;
using namespace weave::render;
using namespace weave::render::testing;

namespace {

// Area coverage by painter's algorithm over 32 x 32 stratum centres per pixel (far to near,
// equal z in submission order, as LESS_OR_EQUAL does): an error below 1/1024 of the area per
// edge crossing, far below what 64 spp resolves.
io::Image coverageReference(const scene::Scene& s, const scene::RenderGeometry& g, int width,
                            int height) {
    constexpr int kSub = 32;
    struct Triangle {
        glm::dvec2 v[3];
        double z;
        std::uint16_t id;
    };
    std::vector<Triangle> triangles;
    for (std::size_t d = 0; d < g.draws.size(); ++d) {
        const scene::DrawRecord& draw = g.draws[d];
        for (std::uint32_t i = 0; i < draw.indexCount; i += 3) {
            Triangle t{};
            for (int j = 0; j < 3; ++j) {
                const glm::vec3 p = g.vertices[g.indices[draw.firstIndex + i + j]].position;
                t.v[j] = {p.x, p.y};
                t.z = p.z;
            }
            t.id = std::uint16_t(d + 1);
            triangles.push_back(t);
        }
    }
    std::stable_sort(triangles.begin(), triangles.end(),
                     [](const Triangle& a, const Triangle& b) { return a.z > b.z; });
    const int sw = width * kSub, sh = height * kSub;
    std::vector<std::uint16_t> ids(std::size_t(sw) * sh, 0);
    for (const Triangle& t : triangles) {
        const auto edge = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
            return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
        };
        const double area = edge(t.v[0], t.v[1], t.v[2]);
        if (area == 0) continue;
        const glm::dvec2 lo = glm::min(glm::min(t.v[0], t.v[1]), t.v[2]);
        const glm::dvec2 hi = glm::max(glm::max(t.v[0], t.v[1]), t.v[2]);
        const int x0 = std::max(0, int(std::floor(lo.x * kSub))),
                  x1 = std::min(sw - 1, int(hi.x * kSub));
        const int y0 = std::max(0, int(std::floor(lo.y * kSub))),
                  y1 = std::min(sh - 1, int(hi.y * kSub));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const glm::dvec2 p((x + 0.5) / kSub, (y + 0.5) / kSub);
                const double e0 = edge(t.v[0], t.v[1], p) * area,
                             e1 = edge(t.v[1], t.v[2], p) * area,
                             e2 = edge(t.v[2], t.v[0], p) * area;
                if (e0 >= 0 && e1 >= 0 && e2 >= 0) ids[std::size_t(y) * sw + x] = t.id;
            }
    }
    io::Image out(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            glm::dvec3 sum(0.0);
            for (int j = 0; j < kSub; ++j)
                for (int i = 0; i < kSub; ++i) {
                    const std::uint16_t id = ids[std::size_t(y * kSub + j) * sw + x * kSub + i];
                    sum += id == 0 ? glm::dvec3(s.background)
                                   : glm::dvec3(s.materials[g.draws[id - 1].material].color);
                }
            sum /= double(kSub * kSub);
            out.at(x, y) = {float(sum.r), float(sum.g), float(sum.b), 1.0f};
        }
    return out;
}

double rmse(const io::Image& a, const io::Image& b) {
    double sum = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const io::Rgba &p = a.at(x, y), &q = b.at(x, y);
            const double dr = double(p.r) - double(q.r), dg = double(p.g) - double(q.g),
                         db = double(p.b) - double(q.b);
            sum += dr * dr + dg * dg + db * db;
        }
    return std::sqrt(sum / (3.0 * a.width() * a.height()));
}

} // namespace

TEST_CASE_METHOD(ValidatedContext, "ssaa converges to the exact coverage of flat triangles",
                 "[ssaa]") {
    const int width = 128, height = 96;
    const scene::Scene s = scene::loadScene("triangles", width, height);
    for (const scene::Material& m : s.materials)
        REQUIRE(m.kind == scene::MaterialKind::flat); // the reference knows flat colours only
    const io::Image reference =
        coverageReference(s, scene::buildRenderGeometry(s, width, height), width, height);
    std::vector<double> errors;
    for (int spp : {4, 16, 64}) {
        ForwardRun run(ctx, s, forwardSettings(BackendKind::Ssaa, width, height, spp));
        const FrameResult frame = run.render();
        errors.push_back(rmse(frame.image, reference));
        UNSCOPED_INFO("ssaa " << spp << " spp: RMSE " << errors.back());
    }
    // Regular supersampling's edge error falls with the stratum size (1/sqrt(spp) pixels).
    CHECK(errors[0] > errors[1]);
    CHECK(errors[1] > errors[2]);
    CHECK(errors[2] < 0.01);
}

TEST_CASE_METHOD(ValidatedContext, "ssaa and msaa refuse what they cannot do", "[ssaa][msaa]") {
    const scene::Scene s = scene::loadScene("triangles", 32, 32);
    RenderSettings tent = forwardSettings(BackendKind::Ssaa, 32, 32, 4);
    tent.filter = resolve::parseFilter("tent");
    // The plan or the backend rejects it; either way a RenderError that names box.
    CHECK_THROWS_AS(ForwardRun(ctx, s, tent), RenderError);
    CHECK_THROWS_AS(ForwardRun(ctx, s, forwardSettings(BackendKind::Msaa, 32, 32, 8)), RenderError);
}
