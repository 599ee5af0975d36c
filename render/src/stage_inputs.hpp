// What a frame depends on, for "same inputs → nothing to do" (docs/render.md, Incrementality).
#pragma once

#include <string>

#include "athletics/shot.hpp"

namespace athletics::render {

// Canonical text of the parts of the shot the render stage reads besides the cache: name,
// fps and first frame (they map frames to times), camera, lights, render settings, props.
// Actors, choreography and the sim block enter through the sim cache's input_hash instead.
std::string renderInputsCanonical(const Shot& shot);

// The frames to work on: [first, last] as asked (-1 = the shot's own end). Throws InputError
// unless they lie within the shot's frames.
struct FrameRange {
  int first = 0, last = 0;
};
FrameRange checkedFrameRange(const Shot& shot, int first, int last);

}  // namespace athletics::render
