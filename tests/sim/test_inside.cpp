// Kernel::all_inside(tol), the invariant the tests check after every stop: a ball touching a
// side or z wall (its centre half a diameter from it) is inside with any tolerance >= 0, and not
// with a negative one (clear of the walls by |tol|); one clear by 2 |tol| is inside, one clear by
// |tol| / 2 is not: on each wall of a cell that is not square.
#include <gtest/gtest.h>

#include <vector>

#include "sim/drive.h"
#include "sim/kernel.h"

namespace {

using sim::Vec3;

TEST(AllInside, ABallTouchingAWallIsInsideWithinAnyToleranceAndClearOfItOnlyByWhatItKeeps) {
  sim::GasParams gas;
  gas.box = Vec3(7.0, 9.0, 13.0);
  gas.n = 1;
  sim::DriveParams d;
  d.law = sim::Law::Static;
  sim::Kernel k(gas, sim::make_wall_law(d, gas.box.z()));
  const double tol = 1e-6;
  const Vec3 centre(3.5, 4.5, 6.5);
  // A ball at `at` along `axis` (place() takes only balls inside), judged with tolerance t: a
  // negative t asks it to be clear of the walls by |t|.
  auto inside_at = [&](int axis, double at, double t) {
    Vec3 r = centre;
    r[axis] = at;
    k.place(std::vector<Vec3>{r}, std::vector<Vec3>{Vec3(0, 0, 0)});
    return k.all_inside(t);
  };
  for (int a = 0; a < 3; ++a) {
    const double lo = 0.5, hi = gas.box[a] - 0.5;  // the centre's range: touching each wall
    EXPECT_TRUE(inside_at(a, lo, tol)) << "axis " << a;
    EXPECT_TRUE(inside_at(a, hi, tol)) << "axis " << a;
    EXPECT_TRUE(inside_at(a, lo, 0.0)) << "axis " << a;
    EXPECT_TRUE(inside_at(a, hi, 0.0)) << "axis " << a;
    EXPECT_FALSE(inside_at(a, lo, -tol)) << "axis " << a;  // touching: not clear by tol
    EXPECT_FALSE(inside_at(a, hi, -tol)) << "axis " << a;
    EXPECT_TRUE(inside_at(a, lo + 2 * tol, -tol)) << "axis " << a;
    EXPECT_TRUE(inside_at(a, hi - 2 * tol, -tol)) << "axis " << a;
    EXPECT_FALSE(inside_at(a, lo + tol / 2, -tol)) << "axis " << a;
    EXPECT_FALSE(inside_at(a, hi - tol / 2, -tol)) << "axis " << a;
  }
}

}  // namespace
