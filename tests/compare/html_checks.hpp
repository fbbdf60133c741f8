// Checks on the HTML pages rampart writes: the ids of their inline SVG
// figures, and how headless Chromium draws those figures.
#pragma once

#include <cairo.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace rampart_test {

namespace fs = std::filesystem;

// The <svg>...</svg> elements of a page, in page order (not nested).
inline std::vector<std::string> svg_elements(const std::string& html) {
  std::vector<std::string> found;
  for (std::size_t at = html.find("<svg"); at != std::string::npos;
       at = html.find("<svg", at)) {
    const std::size_t end = html.find("</svg>", at);
    if (end == std::string::npos) break;
    found.push_back(html.substr(at, end + 6 - at));
    at = end + 6;
  }
  return found;
}

// The value after each `key` up to `stop` (e.g. key `id="`, stop '"').
inline std::vector<std::string> values_after(const std::string& text,
                                             const std::string& key,
                                             char stop) {
  std::vector<std::string> found;
  for (std::size_t at = text.find(key); at != std::string::npos;
       at = text.find(key, at + 1)) {
    const std::size_t from = at + key.size(), to = text.find(stop, from);
    if (to == std::string::npos) break;
    found.push_back(text.substr(from, to - from));
  }
  return found;
}

// What is wrong with the ids of a page, one line per fault; empty when
// every id is defined once in the page and every reference inside a
// figure (href="#x", url(#x)) names an id of that same figure. A browser
// resolves a reference to the first element of that id anywhere in the
// page, so a figure whose references leave it is drawn with another
// figure's glyphs or clips.
inline std::string id_problems(const std::string& html) {
  std::string faults;
  std::map<std::string, int> count;
  for (const std::string& id : values_after(html, " id=\"", '"')) ++count[id];
  for (const auto& [id, n] : count)
    if (n > 1)
      faults += "id " + id + " defined " + std::to_string(n) + " times\n";
  const std::vector<std::string> figures = svg_elements(html);
  for (std::size_t f = 0; f < figures.size(); ++f) {
    const auto own = values_after(figures[f], " id=\"", '"');
    const std::set<std::string> ids(own.begin(), own.end());
    std::vector<std::string> refs = values_after(figures[f], "href=\"#", '"');
    for (const std::string& r : values_after(figures[f], "url(#", ')'))
      refs.push_back(r);
    for (const std::string& r : refs)
      if (!ids.count(r))
        faults += "figure " + std::to_string(f + 1) + " refers to #" + r +
                  (count.count(r) ? ", defined outside it\n" : ", undefined\n");
  }
  return faults;
}

// Headless Chromium's screenshot of an HTML file; false when it fails.
inline bool chromium_screenshot(const fs::path& html, const fs::path& png,
                                int width, int height) {
  const std::string cmd =
      "chromium --headless --no-sandbox --disable-gpu --hide-scrollbars "
      "--disable-dev-shm-usage --user-data-dir=" +
      (html.parent_path() / "chromium_profile").string() +
      " --window-size=" + std::to_string(width) + "," + std::to_string(height) +
      " --screenshot=" + png.string() + " file://" +
      fs::absolute(html).string() + " > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

// Blocks of 4 x 4 pixels whose mean colour differs between two PNGs of
// the same size by more than 32 (of 255) in a channel; -1 when either
// cannot be read or the sizes differ. Averaging over a block passes the
// anti-aliasing Chromium varies from one draw of the same picture to the
// next (single pixels along a glyph's edge, seen up to 24 in one page) and
// keeps a glyph drawn as another (every pixel of the glyph's box).
inline long differing_blocks(const fs::path& a, const fs::path& b) {
  cairo_surface_t* sa = cairo_image_surface_create_from_png(a.c_str());
  cairo_surface_t* sb = cairo_image_surface_create_from_png(b.c_str());
  long differing = -1;
  if (cairo_surface_status(sa) == CAIRO_STATUS_SUCCESS &&
      cairo_surface_status(sb) == CAIRO_STATUS_SUCCESS &&
      cairo_image_surface_get_width(sa) == cairo_image_surface_get_width(sb) &&
      cairo_image_surface_get_height(sa) ==
          cairo_image_surface_get_height(sb)) {
    cairo_surface_flush(sa);
    cairo_surface_flush(sb);
    const int w = cairo_image_surface_get_width(sa),
              h = cairo_image_surface_get_height(sa), n = 4;
    const auto channel_sum = [n](cairo_surface_t* s, int x0, int y0, int c) {
      int sum = 0;
      for (int y = y0; y < y0 + n; ++y)
        for (int x = x0; x < x0 + n; ++x)
          sum += cairo_image_surface_get_data(
              s)[y * cairo_image_surface_get_stride(s) + 4 * x + c];
      return sum;
    };
    differing = 0;
    for (int y = 0; y + n <= h; y += n)
      for (int x = 0; x + n <= w; x += n)
        for (int c = 0; c < 3; ++c)
          if (std::abs(channel_sum(sa, x, y, c) - channel_sum(sb, x, y, c)) >
              32 * n * n) {
            ++differing;
            break;
          }
  }
  cairo_surface_destroy(sa);
  cairo_surface_destroy(sb);
  return differing;
}

// The height in px of an SVG element drawn `width` px wide, from its
// width and height attributes (cairo writes them in pt); 0 when absent.
inline int svg_height_at(const std::string& svg, int width) {
  const auto w = values_after(svg, " width=\"", '"');
  const auto h = values_after(svg, " height=\"", '"');
  if (w.empty() || h.empty()) return 0;
  const double ratio = std::atof(h[0].c_str()) / std::atof(w[0].c_str());
  return static_cast<int>(std::ceil(width * ratio));
}

// How many blocks of pixels differ (differing_blocks) between a page's figures
// drawn inline, one after another in one page as the page has them, and the
// same figures each inline in a page of its own (an iframe: a document where no
// other figure's ids exist), at one width. 0 when the inline figures draw as
// they should; -1 when Chromium fails. Files go to `dir`.
inline long inline_figures_misdrawn(const std::string& html,
                                    const fs::path& dir) {
  const int width = 480;
  const std::vector<std::string> figures = svg_elements(html);
  const std::string head =
      "<!DOCTYPE html><html><head><style>body{margin:0}div,iframe{display:"
      "block;border:0;overflow:hidden;width:480px}svg{display:block;width:"
      "480px;height:auto}</style></head><body>";
  std::string together = head, apart = head;
  int total = 0;
  for (std::size_t f = 0; f < figures.size(); ++f) {
    const int h = svg_height_at(figures[f], width);
    total += h;
    const std::string box = "height:" + std::to_string(h) + "px";
    const std::string name = "figure_" + std::to_string(f + 1) + ".html";
    std::ofstream(dir / name) << head << figures[f] << "</body></html>";
    together += "<div style=\"" + box + "\">" + figures[f] + "</div>";
    apart += "<iframe style=\"" + box + "\" src=\"" + name + "\"></iframe>";
  }
  std::ofstream(dir / "figures_together.html") << together << "</body></html>";
  std::ofstream(dir / "figures_apart.html") << apart << "</body></html>";
  if (!chromium_screenshot(dir / "figures_together.html",
                           dir / "figures_together.png", width, total) ||
      !chromium_screenshot(dir / "figures_apart.html",
                           dir / "figures_apart.png", width, total))
    return -1;
  return differing_blocks(dir / "figures_together.png",
                          dir / "figures_apart.png");
}

}  // namespace rampart_test
