#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "core/field_list.hpp"

namespace gs {
namespace {

struct Record {
  double stress = 7e5;
  int periods = 40;
  std::vector<double> history = {1.0, 2.0};
  double unlisted = -1;  // a member a record keeps out of its stored form
};
GS_DESCRIBE(Record, stress, periods, history)

/// Twenty-five members: more than a hand-written expansion would cover.
struct Wide {
  int a0 = 0, a1 = 1, a2 = 2, a3 = 3, a4 = 4, a5 = 5, a6 = 6, a7 = 7, a8 = 8, a9 = 9, b0 = 10,
      b1 = 11, b2 = 12, b3 = 13, b4 = 14, b5 = 15, b6 = 16, b7 = 17, b8 = 18, b9 = 19, c0 = 20,
      c1 = 21, c2 = 22, c3 = 23, c4 = 24;
};
GS_DESCRIBE(Wide, a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, b0, b1, b2, b3, b4, b5, b6, b7, b8, b9,
            c0, c1, c2, c3, c4)

TEST(FieldList, AWriterSeesEveryListedMemberUnderItsOwnNameInOrder) {
  const Record r;
  std::vector<std::string> names;
  double stress = 0;
  fields(r, [&](const char* name, const auto& member) {
    names.push_back(name);
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(member)>, double>) stress = member;
  });
  EXPECT_EQ(names, (std::vector<std::string>{"stress", "periods", "history"}));
  EXPECT_EQ(stress, 7e5);
}

TEST(FieldList, AReaderWritesThroughTheSameList) {
  Record r;
  fields(r, [](const char*, auto& member) {
    using T = std::remove_cvref_t<decltype(member)>;
    if constexpr (std::is_same_v<T, double>) member = 1.5;
    if constexpr (std::is_same_v<T, int>) member = 3;
    if constexpr (std::is_same_v<T, std::vector<double>>) member.push_back(4.0);
  });
  EXPECT_EQ(r.stress, 1.5);
  EXPECT_EQ(r.periods, 3);
  EXPECT_EQ(r.history, (std::vector<double>{1.0, 2.0, 4.0}));
  EXPECT_EQ(r.unlisted, -1);
}

TEST(FieldList, ALongListExpandsCompletely) {
  const Wide w;
  std::vector<std::pair<std::string, int>> seen;
  fields(w, [&](const char* name, int v) { seen.emplace_back(name, v); });
  ASSERT_EQ(seen.size(), 25u);
  for (int k = 0; k < 25; ++k)
    EXPECT_EQ(seen[std::size_t(k)].second, k) << seen[std::size_t(k)].first;
  EXPECT_EQ(seen.front().first, "a0");
  EXPECT_EQ(seen.back().first, "c4");
}

}  // namespace
}  // namespace gs
