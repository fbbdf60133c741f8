// SVG documents placed inside an HTML page. Private to compare/.
#pragma once

#include <string>

namespace rampart::compare {

// `svg` (a whole document, as cairo writes it) as an element of a page:
// the XML prologue dropped and every id it defines renamed `prefix-id`,
// with each reference to one of them (href="#id", url(#id)) following.
// Cairo numbers its glyphs, clips and surfaces the same way in every file
// (glyph0-1, clip1, ...), and a page resolves a reference to the first
// element of that id anywhere in it: without the renaming every figure
// after the first would be drawn with the first figure's glyphs. A page
// needs a different `prefix` for each figure. Empty when `svg` holds no
// <svg> element.
std::string inline_svg(const std::string& svg, const std::string& prefix);

}  // namespace rampart::compare
