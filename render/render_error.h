// The renderer's one error type: a GL context that cannot start, a shader that does not compile,
// a codec or a cairo surface that fails. Every library error is turned into one at the edge.
#pragma once

#include <stdexcept>

namespace render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace render
