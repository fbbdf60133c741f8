// Figures inlined in an HTML page keep their own glyphs: cairo numbers the
// ids of every SVG it writes the same way, and a page resolves a reference
// to the first element of an id anywhere in it.
#include <gtest/gtest.h>

#include "cli_helpers.hpp"
#include "figures/inline_svg.hpp"
#include "html_checks.hpp"
#include "rampart/compare/figures/plot.hpp"

namespace {

using namespace rampart_test;
using rampart::compare::inline_svg;
using rampart::compare::Plot;
using rampart::compare::plot_svg;
using rampart::compare::PlotSeries;

// Two charts whose tick labels differ (0-8 against 0-0.25), as the K and
// void-ratio figures of a report do.
std::vector<std::string> two_charts() {
  std::vector<std::string> svgs;
  for (double top : {8.0, 0.25}) {
    Plot p;
    p.title = top > 1 ? "K" : "void ratio";
    p.x_label = "x";
    p.y_label = "y";
    PlotSeries s;
    s.x = {0, 1, 2};
    s.y = {0, top / 2, top};
    p.series.push_back(s);
    svgs.push_back(plot_svg(p));
  }
  return svgs;
}

std::string page(const std::vector<std::string>& figures) {
  std::string h = "<!DOCTYPE html><html><body>";
  for (const std::string& f : figures) h += f;
  return h + "</body></html>";
}

}  // namespace

TEST(InlineFigures, IdsAndTheirReferencesTakeThePrefix) {
  const std::string svg =
      "<?xml version=\"1.0\"?>\n<svg><defs><symbol id=\"glyph0-1\"/>"
      "<clipPath id=\"clip1\"/></defs><use xlink:href=\"#glyph0-1\"/>"
      "<g clip-path=\"url(#clip1)\" fill=\"#ff0000\"><use href=\"#other\"/>"
      "</g></svg>";
  EXPECT_EQ(inline_svg(svg, "f2"),
            "<svg><defs><symbol id=\"f2-glyph0-1\"/><clipPath "
            "id=\"f2-clip1\"/></defs><use xlink:href=\"#f2-glyph0-1\"/><g "
            "clip-path=\"url(#f2-clip1)\" fill=\"#ff0000\"><use "
            "href=\"#other\"/></g></svg>");
  EXPECT_EQ(inline_svg("no figure", "f"), "");
}

// The check on the reports' ids finds the fault of cairo SVGs placed in a
// page as they are, and none once each has its prefix.
TEST(InlineFigures, TheIdCheckFindsSharedGlyphIds) {
  const auto svgs = two_charts();
  const std::string raw = page({svgs[0].substr(svgs[0].find("<svg")),
                                svgs[1].substr(svgs[1].find("<svg"))});
  EXPECT_NE(id_problems(raw).find("glyph0-1 defined 2 times"),
            std::string::npos)
      << id_problems(raw);
  EXPECT_EQ(
      id_problems(page({inline_svg(svgs[0], "a"), inline_svg(svgs[1], "b")})),
      "");
}

// Drawn by Chromium: the second chart of a page of raw cairo SVGs takes
// the first chart's glyphs (its title differs from the chart drawn in a
// page of its own), and with the prefixes it draws as in a page of its
// own. This is the check the reports' tests apply to their figures; on the
// report of the default comparison with its figures' ids left as cairo
// wrote them it finds 291 blocks.
TEST(InlineFigures, ChromiumDrawsPrefixedFiguresAsOnTheirOwn) {
  const auto svgs = two_charts();
  const fs::path d = fresh_dir("inline_figures");
  fs::create_directories(d / "raw");
  fs::create_directories(d / "prefixed");
  const long raw =
      inline_figures_misdrawn(page({svgs[0].substr(svgs[0].find("<svg")),
                                    svgs[1].substr(svgs[1].find("<svg"))}),
                              d / "raw");
  const long prefixed = inline_figures_misdrawn(
      page({inline_svg(svgs[0], "a"), inline_svg(svgs[1], "b")}),
      d / "prefixed");
  ASSERT_GE(raw, 0) << "chromium failed";
  EXPECT_GT(raw, 0);  // "void ratio" drawn as "Koid ratio"
  EXPECT_EQ(prefixed, 0);
}
