// The contact sheet's HTML: captions' plot markup turned into tags, every other character escaped,
// exact strings on hand-built captions.
#include <gtest/gtest.h>

#include <string>

#include "app/products/thumb_sheet.h"

namespace {

TEST(ThumbSheetMarkup, OneCharacterSubscriptsAndSuperscriptsTakeTheNextCharacterOnly) {
  EXPECT_EQ(app::html_markup("V_e"), "V<sub>e</sub>");
  EXPECT_EQ(app::html_markup("V_ez"), "V<sub>e</sub>z");
  EXPECT_EQ(app::html_markup("x^2 + y^3"), "x<sup>2</sup> + y<sup>3</sup>");
  EXPECT_EQ(app::html_markup("T_z/V_e^2"), "T<sub>z</sub>/V<sub>e</sub><sup>2</sup>");
}

TEST(ThumbSheetMarkup, BracedGroupsAreTakenWholeAndTheBracesDropped) {
  EXPECT_EQ(app::html_markup("T_{+}"), "T<sub>+</sub>");
  EXPECT_EQ(app::html_markup("P_{+-} and 10^{-3}"), "P<sub>+-</sub> and 10<sup>-3</sup>");
  EXPECT_EQ(app::html_markup("a_{}b"), "a<sub></sub>b");
  // An unclosed group runs to the end of the caption.
  EXPECT_EQ(app::html_markup("n_{rest"), "n<sub>rest</sub>");
}

TEST(ThumbSheetMarkup, EverythingElseIsEscapedInsideAndOutsideTheTags) {
  EXPECT_EQ(app::html_markup("a<b & \"c\" 'd'"), "a&lt;b &amp; &quot;c&quot; &#39;d&#39;");
  EXPECT_EQ(app::html_markup("x_<"), "x<sub>&lt;</sub>");
  EXPECT_EQ(app::html_markup("x_{<&>}"), "x<sub>&lt;&amp;&gt;</sub>");
}

TEST(ThumbSheetMarkup, AMarkOnTheLastCharacterOrNoMarkAtAllIsKept) {
  EXPECT_EQ(app::html_markup(""), "");
  EXPECT_EQ(app::html_markup("x_"), "x_");
  EXPECT_EQ(app::html_markup("x^"), "x^");
  EXPECT_EQ(app::html_markup("N = 1200, e = 0.8"), "N = 1200, e = 0.8");
}

}  // namespace
