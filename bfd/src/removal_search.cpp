// Depth-first search over removal orders for the exact compiler (docs/compilers.md, "exact").
#include "bfd/removal_search.hpp"

#include <algorithm>
#include <array>
#include <unordered_map>

#include "bfd/disassembly.hpp"
#include "bfd/planar.hpp"
#include "bfd/rollback_disjoint_sets.hpp"
#include "termes/model/random.hpp"

namespace termes::bfd {

namespace {

// The cut-vertex test of bfd-planar (fact 6 of docs/compilers.md; the geometry is
// CornerSquares) with the faces in disjoint sets that can be rolled back, so that the search can
// undo removals.
class UndoableFaces {
 public:
  explicit UndoableFaces(const DisassemblyState& state)
      : squares_(state), faces_(squares_.count()) {
    squares_.join_initial_faces([this](Square a, Square b) { faces_.unite(a, b); }, [] {});
  }

  // Whether removing the candidate leaves the (connected) unremoved part connected.
  bool keeps_connected(const RemovalNeighbourhood& v) const {
    std::array<Square, 4> faces{};
    return !repeats_a_face(faces, angle_faces(v, faces));
  }

  // Records the removal of v (gathered before the removal); undo_last_removal undoes it.
  void on_removed(const RemovalNeighbourhood& v) {
    marks_.push_back(faces_.mark());
    std::array<Square, 4> faces{};
    const unsigned angles = angle_faces(v, faces);
    for (unsigned a = 1; a < angles; ++a) faces_.unite(faces[0], faces[a]);
  }
  void undo_last_removal() {
    faces_.undo_to(marks_.back());
    marks_.pop_back();
  }

 private:
  using Square = CornerSquares::Square;
  unsigned angle_faces(const RemovalNeighbourhood& v, std::array<Square, 4>& faces) const {
    return squares_.angle_faces(
        v, [this](Square q) { return faces_.find(q); }, faces);
  }

  CornerSquares squares_;
  RollbackDisjointSets faces_;
  std::vector<std::size_t> marks_;
};

// The unremoved locations with a removed traversable neighbour: where removals can happen.
// Kept up to date, and undone, removal by removal.
class Frontier {
 public:
  explicit Frontier(const Structure& s)
      : removed_steps_(s.cell_count(), 0), position_(s.cell_count(), absent) {}

  const std::vector<Index>& members() const { return members_; }

  // v is about to be removed; `around` was gathered before.
  void on_removed(const RemovalNeighbourhood& around) {
    erase(around.location);
    const unsigned steps = around.remaining_edges();
    for (unsigned d = 0; d < 4; ++d)
      if ((steps & (1u << d)) && removed_steps_[around.neighbours[d]]++ == 0)
        insert(around.neighbours[d]);
  }
  // Undoes on_removed for the same neighbourhood.
  void on_restored(const RemovalNeighbourhood& around) {
    const unsigned steps = around.remaining_edges();
    for (unsigned d = 0; d < 4; ++d)
      if ((steps & (1u << d)) && --removed_steps_[around.neighbours[d]] == 0)
        erase(around.neighbours[d]);
    if (removed_steps_[around.location] > 0) insert(around.location);
  }

 private:
  static constexpr std::uint32_t absent = ~0u;
  void insert(Index v) {
    position_[v] = static_cast<std::uint32_t>(members_.size());
    members_.push_back(v);
  }
  void erase(Index v) {
    const std::uint32_t at = position_[v];
    if (at == absent) return;
    members_[at] = members_.back();
    position_[members_[at]] = at;
    members_.pop_back();
    position_[v] = absent;
  }

  std::vector<std::uint8_t> removed_steps_;  // per cell: removed traversable neighbours
  std::vector<std::uint32_t> position_;      // per cell: index in members_, or absent
  std::vector<Index> members_;
};

// Failed states, remembered exactly: a 128-bit Zobrist key finds candidates, the removed set
// itself (one bit per cell) confirms them, so a collision can never prune a live state.
class FailedStates {
 public:
  FailedStates(const Structure& s, std::size_t budget_bytes)
      : words_((s.cell_count() + 63) / 64),
        budget_(budget_bytes),
        current_(words_, 0),
        zobrist_(s.cell_count()) {
    Random random(0x5EEDFACEu);
    for (auto& [low, high] : zobrist_) low = random.next(), high = random.next();
  }

  void toggle(Index v) {
    current_[v / 64] ^= std::uint64_t{1} << (v % 64);
    key_.low ^= zobrist_[v].first;
    key_.high ^= zobrist_[v].second;
  }
  bool current_failed() const {
    const auto [first, last] = table_.equal_range(key_);
    for (auto it = first; it != last; ++it)
      if (std::equal(current_.begin(), current_.end(), sets_.begin() + it->second * words_))
        return true;
    return false;
  }
  void remember_current() {
    if (bytes() + words_ * 8 + 48 > budget_) return;
    table_.emplace(key_, sets_.size() / words_);
    sets_.insert(sets_.end(), current_.begin(), current_.end());
  }
  std::uint64_t size() const { return table_.size(); }

 private:
  struct Key {
    std::uint64_t low = 0, high = 0;
    friend bool operator==(const Key&, const Key&) = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const { return static_cast<std::size_t>(k.low); }
  };
  std::size_t bytes() const { return sets_.size() * 8 + table_.size() * 48; }

  std::size_t words_;
  std::size_t budget_;
  std::vector<std::uint64_t> current_;
  Key key_;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> zobrist_;
  std::unordered_multimap<Key, std::size_t, KeyHash> table_;
  std::vector<std::uint64_t> sets_;  // the remembered removed sets, words_ words each
};

class RemovalSearch {
 public:
  RemovalSearch(const Structure& s, StopCondition& stop, const RemovalSearchOptions& options)
      : s_(s),
        stop_(stop),
        options_(options),
        state_(s),
        faces_(state_),
        frontier_(s),
        failed_(s, options.memo_bytes),
        distance_(distances_from_start(s)) {}

  RemovalSearchOutcome run() {
    for (const Index e : s_.exits()) remove(e);
    std::vector<Frame> stack;
    if (state_.remaining() == 0) return finish(RemovalSearchEnd::found);
    stack.push_back(expand());
    while (!stack.empty()) {
      if (stop_.should_stop(outcome_.nodes)) return finish(RemovalSearchEnd::stopped);
      stop_.report("search", state_.removed_count(), s_.location_count());
      Frame& frame = stack.back();
      if (frame.next == frame.candidates.size()) {
        // Every removal from here failed (or there was none): this state is a dead end.
        failed_.remember_current();
        stack.pop_back();
        if (stack.empty()) break;
        restore();
        continue;
      }
      const Index v = frame.candidates[frame.next++];
      ++outcome_.nodes;
      remove(v);
      outcome_.deepest = std::max(outcome_.deepest, state_.removed_count());
      if (state_.remaining() == 0) return finish(RemovalSearchEnd::found);
      if (failed_.current_failed()) {
        ++outcome_.memo_hits;
        restore();
        continue;
      }
      stack.push_back(expand());
    }
    return finish(RemovalSearchEnd::exhausted);
  }

 private:
  struct Frame {
    std::vector<Index> candidates;
    std::size_t next = 0;
  };

  void remove(Index v) {
    const RemovalNeighbourhood around = neighbourhood(state_, v);
    faces_.on_removed(around);
    frontier_.on_removed(around);
    failed_.toggle(v);
    state_.remove(around);
  }
  void restore() {
    const Index v = state_.removal_order().back();
    state_.restore_last();
    const RemovalNeighbourhood around = neighbourhood(state_, v);
    faces_.undo_last_removal();
    frontier_.on_restored(around);
    failed_.toggle(v);
  }

  // The removable locations of the current state, best first; a single safe leaf if there is one.
  Frame expand() {
    Frame frame;
    if (state_.remaining() == 1) {  // only the start is left
      frame.candidates.push_back(s_.start());
      return frame;
    }
    for (const Index v : frontier_.members()) {
      if (v == s_.start()) continue;
      const RemovalNeighbourhood around = neighbourhood(state_, v);
      if (local_blockers(state_, around) != 0 || !faces_.keeps_connected(around)) continue;
      if (options_.safe_leaf_moves && direction_count(around.remaining_edges()) <= 1) {
        ++outcome_.safe_moves;
        frame.candidates.assign(1, v);
        return frame;
      }
      frame.candidates.push_back(v);
    }
    if (frame.candidates.empty()) ++outcome_.dead_ends;
    std::sort(frame.candidates.begin(), frame.candidates.end(), [&](Index a, Index b) {
      return distance_[a] != distance_[b] ? distance_[a] > distance_[b] : a < b;
    });
    return frame;
  }

  RemovalSearchOutcome finish(RemovalSearchEnd end) {
    outcome_.end = end;
    outcome_.memo_states = failed_.size();
    if (end == RemovalSearchEnd::found) outcome_.order = state_.removal_order();
    return outcome_;
  }

  const Structure& s_;
  StopCondition& stop_;
  const RemovalSearchOptions& options_;
  DisassemblyState state_;
  UndoableFaces faces_;
  Frontier frontier_;
  FailedStates failed_;
  std::vector<std::uint32_t> distance_;
  RemovalSearchOutcome outcome_;
};

}  // namespace

std::vector<std::uint32_t> distances_from_start(const Structure& s) {
  return breadth_first_distances(traversable_graph(s), s.start());
}

RemovalSearchOutcome search_removal_order(const Structure& structure, StopCondition& stop,
                                          const RemovalSearchOptions& options) {
  return RemovalSearch(structure, stop, options).run();
}

}  // namespace termes::bfd
