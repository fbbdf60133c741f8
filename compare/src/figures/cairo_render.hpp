// Rendering a cairo drawing into PNG, PDF or SVG bytes, shared by the
// charts and the particle maps.
#pragma once

#include <cairo.h>

#include <filesystem>
#include <functional>
#include <string>

namespace rampart::compare {

// `kind` is "png", "pdf" or "svg"; width and height in pt (px for PNG,
// rounded up). Throws OutputError with cairo's message on failure.
std::string render_cairo(const std::string& kind, double width, double height,
                         const std::function<void(cairo_t*)>& draw);

// STEM.png, STEM.pdf and STEM.svg, each written atomically; returns the
// SVG text.
std::string write_cairo_figure(const std::filesystem::path& stem, double width,
                               double height,
                               const std::function<void(cairo_t*)>& draw);

}  // namespace rampart::compare
