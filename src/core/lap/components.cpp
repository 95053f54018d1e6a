#include "mot3d/lap.hpp"

namespace mot3d::lap {

namespace {

int find_root(int* parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// Counting sort of the items 0..n-1 (entries or nodes) by component, keeping their order;
// items with component -1 are left out. `next` holds `count` ints.
void group(const int* comp_of_item, int n, int count, int* next, std::vector<int>& items, std::vector<int>& begin) {
  begin.assign(static_cast<std::size_t>(count + 1), 0);
  for (int i = 0; i < n; ++i)
    if (comp_of_item[i] >= 0) ++begin[static_cast<std::size_t>(comp_of_item[i] + 1)];
  for (int k = 0; k < count; ++k) begin[static_cast<std::size_t>(k + 1)] += begin[static_cast<std::size_t>(k)];
  items.resize(static_cast<std::size_t>(begin.back()));
  for (int k = 0; k < count; ++k) next[k] = begin[static_cast<std::size_t>(k)];
  for (int i = 0; i < n; ++i)
    if (comp_of_item[i] >= 0) items[static_cast<std::size_t>(next[comp_of_item[i]]++)] = i;
}

}  // namespace

void split_components(const SparseCost& m, Components& out, std::vector<int>& scratch) {
  // Nodes: rows [0, rows), columns [rows, rows + cols).
  const int nodes = m.rows + m.cols, edges = static_cast<int>(m.entries.size());
  scratch.assign(static_cast<std::size_t>(3 * nodes + 2 * edges), -1);
  int* parent = scratch.data();
  int* comp_of_root = parent + nodes;
  int* comp_of_node = comp_of_root + nodes;
  int* comp_of_entry = comp_of_node + nodes;
  int* next = comp_of_entry + edges;  // at most one component per entry
  for (int i = 0; i < nodes; ++i) parent[i] = i;
  for (const CostEntry& e : m.entries) {
    const int a = find_root(parent, e.row), b = find_root(parent, m.rows + e.col);
    if (a != b) parent[a] = b;
  }
  int count = 0;
  for (int i = 0; i < edges; ++i) {
    const CostEntry& e = m.entries[static_cast<std::size_t>(i)];
    int& c = comp_of_root[find_root(parent, e.row)];
    if (c < 0) c = count++;
    comp_of_entry[i] = comp_of_node[e.row] = comp_of_node[m.rows + e.col] = c;
  }
  group(comp_of_entry, edges, count, next, out.entries, out.entry_begin);
  group(comp_of_node, m.rows, count, next, out.rows, out.row_begin);
  group(comp_of_node + m.rows, m.cols, count, next, out.cols, out.col_begin);
}

}  // namespace mot3d::lap
