// A figure's numbers as CSV (render/plot_data.h) on a figure built by hand: the exact text, a
// field quoted where it holds a comma or a quote, every point at 17 digits, errors empty where
// a series has none, and a non-drawn point as nan.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "render/plot_data.h"

namespace {

TEST(PlotData, EveryPointOfEverySeriesIsARowWithItsPanelAndStyle) {
  render::Figure f;
  f.panels.resize(2);
  f.panels[0].tag = "(a)";
  f.panels[0].title = "ST Sym, N = 12";
  f.panels[0].x.label = "z / D";
  f.panels[0].y.label = "T_{+} / m V_e^{2}";
  render::Series s;
  s.label = "T_{+} window 1";
  s.color = {1.0f, 0.0f, 0.5f};
  s.dash = {5, 3};
  s.x = {0.5, 1.5};
  s.y = {0.1, NAN};
  s.err = {0.25, 1e-300};  // at 17 digits: 1e-300
  f.panels[0].series.push_back(s);
  render::Series plain;
  plain.label = "say \"hi\"";
  plain.x = {2.0};
  plain.y = {-3.0};
  f.panels[1].series.push_back(plain);
  std::ostringstream out;
  render::write_figure_csv(f, out);
  EXPECT_EQ(out.str(),
            "panel,tag,title,x_label,y_label,series,colour,dash,x,y,err\n"
            "0,(a),\"ST Sym, N = 12\",z / D,T_{+} / m V_e^{2},T_{+} window 1,#ff0080,5 3,0.5,"
            "0.10000000000000001,0.25\n"
            "0,(a),\"ST Sym, N = 12\",z / D,T_{+} / m V_e^{2},T_{+} window 1,#ff0080,5 3,1.5,nan,1e-300\n"
            "1,,,,,\"say \"\"hi\"\"\",#000000,,2,-3,\n");
}

TEST(PlotData, AFieldIsQuotedOnlyWhereItMustBe) {
  EXPECT_EQ(render::csv_field("z / D"), "z / D");
  EXPECT_EQ(render::csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(render::csv_field("a\"b"), "\"a\"\"b\"");
  EXPECT_EQ(render::csv_field("a\nb"), "\"a\nb\"");
  EXPECT_EQ(render::csv_field(""), "");
}

}  // namespace
