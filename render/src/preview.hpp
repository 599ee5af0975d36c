// Previews of rendered frames: a tone-mapped sRGB PNG per frame, a contact sheet of thumbnails
// and an H.264 MP4 made by ffmpeg from the PNGs (docs/render.md, "Previews").
#pragma once

#include <string>
#include <vector>

#include "exr_output.hpp"
#include "plot_png.hpp"  // RgbImage, writePng

namespace athletics::render {

// Linear radiance to an 8-bit sRGB value: scaled by 2^exposure, then the ACES filmic curve
// fitted by Narkowicz (2015), which rolls highlights off instead of clipping them, then the
// sRGB transfer function, rounded to the nearest code.
uint8_t toneMap(float linear, float exposureScale);

// The RGB planes of a frame, tone mapped; row 0 at the top, as in the EXR.
RgbImage toneMapFrame(const FrameImage& frame, double exposureEv);

// A grid of `columns` thumbnails `thumbnailWidth` px wide (height in the frames' aspect), in
// order, left to right and top to bottom, 2 px apart on dark grey. Box-filtered downscale.
RgbImage contactSheet(const std::vector<RgbImage>& frames, int columns, int thumbnailWidth);

}  // namespace athletics::render
