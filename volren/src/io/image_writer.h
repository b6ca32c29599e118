// image_writer.h - saving rendered images.
//
// Image is premultiplied RGBA with row 0 at the bottom; both writers put the
// top row first in the file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/image.h"

namespace volren {

// An 8- or 16-bit PNG: RGB when every alpha is 1, else RGBA with straight
// (un-premultiplied) colour; values clamped to [0,1] and rounded to nearest.
void write_png(const std::string& path, const Image& img, int bits);

// The same PNG in memory (a frame for the browser viewer).
std::vector<uint8_t> encode_png(const Image& img, int bits);

// A baseline JPEG (4:2:0, libturbojpeg) of an opaque image: add the
// background first, as JPEG keeps no alpha. quality: 1..100.
std::vector<uint8_t> encode_jpeg(const Image& img, int quality);

// The premultiplied floats as a raw NRRD of 4 x width x height (axis 0 of
// kind RGBA), for analysis.
void write_nrrd_float(const std::string& path, const Image& img);

}  // namespace volren
