#include "weave/render/output_route.hpp"

#include <utility>

#include "weave/render/frame.hpp"

namespace weave::render {

namespace {

thread_local OutputRouteScope* currentScope = nullptr;

} // namespace

OutputRouteScope::OutputRouteScope(std::shared_ptr<OutputRoute> route) : route_(std::move(route)) {
    if (currentScope) throw RenderError("OutputRouteScope: a scope is already open on this thread");
    currentScope = this;
}

OutputRouteScope::~OutputRouteScope() {
    currentScope = nullptr;
}

std::shared_ptr<OutputRoute> OutputRouteScope::bindCurrent() {
    if (!currentScope) return std::make_shared<OutputRoute>();
    ++currentScope->bound_;
    return currentScope->route_;
}

} // namespace weave::render
