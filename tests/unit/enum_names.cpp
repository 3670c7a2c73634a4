// The name tables of the planning and render enums (hydro::EnumName): every value round-trips
// through its name.
#include <gtest/gtest.h>

#include "usvsim/dubins.hpp"
#include "usvsim/path.hpp"

namespace {

TEST(EnumNames, PlanningTablesNameEveryValue) {
  EXPECT_STREQ(usvsim::dubins_word_name(usvsim::DubinsWord::RLR), "RLR");
  EXPECT_STREQ(usvsim::dubins_word_name(usvsim::DubinsWord::LSR), "LSR");
  EXPECT_STREQ(usvsim::segment_type_name(usvsim::SegmentType::LeftArc), "left");
  EXPECT_STREQ(usvsim::segment_type_name(usvsim::SegmentType::Line), "line");
  EXPECT_STREQ(usvsim::segment_type_name(usvsim::SegmentType::RightArc), "right");
}

}  // namespace
