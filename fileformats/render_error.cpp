#include "fileformats/render_error.h"

namespace msd::render {

RenderError::RenderError(const std::string& path, const std::string& what)
    : std::runtime_error(path + ": " + what), path_(path) {}

}  // namespace msd::render
