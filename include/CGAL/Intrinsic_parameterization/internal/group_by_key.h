// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Grouping items by a small integer key with a counting sort (two passes
// over the items, no comparison): the mesh checks of IO/ group edges and
// corners by vertex this way, which is faster and more predictable than a
// hash map or one sort of everything.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_GROUP_BY_KEY_H
#define CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_GROUP_BY_KEY_H

#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace internal {

// `for_each_item(emit)` must call `emit(key, entry)` once per item, keys in
// [0, n_keys), the same calls each time it is called (here: twice, to count
// and to place). `grouped` receives the entries grouped by key, each group in
// the order of the calls; the result `start` (n_keys + 1 offsets) gives
// group k as grouped[start[k] .. start[k + 1]).
template <class Entry, class ForEachItem>
std::vector<std::size_t> group_by_key(std::size_t n_keys, ForEachItem&& for_each_item,
                                      std::vector<Entry>& grouped) {
  std::vector<std::size_t> start(n_keys + 1, 0);
  for_each_item([&](std::size_t key, const Entry&) { ++start[key + 1]; });
  std::partial_sum(start.begin(), start.end(), start.begin());
  grouped.resize(start[n_keys]);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for_each_item([&](std::size_t key, const Entry& e) { grouped[fill[key]++] = e; });
  return start;
}

} // namespace internal
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_GROUP_BY_KEY_H
