#include "variable_orderings.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

namespace csp::detail {

namespace {

bool is_candidate(std::uint32_t size) { return size >= 2; }

// VariableOrder::input: a cursor that never passes an unfixed variable. select() moves it
// forward over fixed variables; unfixing a variable below the cursor moves it back. The cursor
// only passes variables fixed since it last stood there, so its moves are paid by the domain
// changes that fixed them.
class InputOrdering final : public VariableOrdering {
 public:
  void start(const DomainView&) override { cursor_ = 0; }

  void domain_size_changed(const DomainView&, Variable x, std::uint32_t old_size,
                           std::uint32_t new_size) override {
    if (!is_candidate(old_size) && is_candidate(new_size) && x.index < cursor_) cursor_ = x.index;
  }

  Variable select(const DomainView& domains) override {
    while (!is_candidate(domains.size(Variable{cursor_}))) ++cursor_;
    return Variable{cursor_};
  }

 private:
  std::uint32_t cursor_ = 0;
};

// Orders of the heap: `before(a, b)` is true when variable a must be chosen before b.
struct SmallestDomainFirst {
  const DomainView* domains = nullptr;

  explicit SmallestDomainFirst(const Model&) {}
  bool operator()(std::uint32_t a, std::uint32_t b) const {
    const std::uint32_t size_a = domains->size(Variable{a});
    const std::uint32_t size_b = domains->size(Variable{b});
    return size_a != size_b ? size_a < size_b : a < b;
  }
};

struct SmallestDomainOverDegreeFirst {
  const DomainView* domains = nullptr;
  std::vector<std::uint32_t> degrees;

  explicit SmallestDomainOverDegreeFirst(const Model& model) {
    degrees.reserve(model.variable_count());
    for (std::uint32_t var = 0; var < model.variable_count(); ++var)
      degrees.push_back(model.degree(Variable{var}));
  }
  // size_a / degree_a < size_b / degree_b, exactly, as size_a * degree_b < size_b * degree_a;
  // a variable of degree 0 compares as +infinity, i.e. after every constrained one.
  bool operator()(std::uint32_t a, std::uint32_t b) const {
    const std::uint64_t left = std::uint64_t{domains->size(Variable{a})} * degrees[b];
    const std::uint64_t right = std::uint64_t{domains->size(Variable{b})} * degrees[a];
    return left != right ? left < right : a < b;
  }
};

// An indexed binary min-heap of the unfixed variables under `Before` (Williams 1964, with a
// position array so that a key change is one sift): O(log n) per domain-size change, O(1) select.
template <class Before>
class HeapOrdering final : public VariableOrdering {
 public:
  explicit HeapOrdering(const Model& model) : before_(model) {}

  void start(const DomainView& domains) override {
    before_.domains = &domains;
    const auto count = static_cast<std::uint32_t>(domains.variable_count());
    position_.assign(count, absent);
    heap_.clear();
    for (std::uint32_t var = 0; var < count; ++var) {
      if (is_candidate(domains.size(Variable{var}))) {
        position_[var] = static_cast<std::uint32_t>(heap_.size());
        heap_.push_back(var);
      }
    }
    for (std::size_t slot = heap_.size() / 2; slot-- > 0;)
      sift_down(static_cast<std::uint32_t>(slot));
  }

  void domain_size_changed(const DomainView&, Variable x, std::uint32_t old_size,
                           std::uint32_t new_size) override {
    const bool was_candidate = is_candidate(old_size);
    const bool is_now_candidate = is_candidate(new_size);
    if (was_candidate && is_now_candidate)
      if (new_size < old_size)
        sift_up(position_[x.index]);
      else
        sift_down(position_[x.index]);
    else if (was_candidate)
      erase(x.index);
    else if (is_now_candidate)
      insert(x.index);
  }

  Variable select(const DomainView&) override {
    if (heap_.empty()) throw std::logic_error("csp: select() called with every variable fixed");
    return Variable{heap_.front()};
  }

 private:
  static constexpr std::uint32_t absent = UINT32_MAX;

  void place(std::uint32_t slot, std::uint32_t var) {
    heap_[slot] = var;
    position_[var] = slot;
  }
  void sift_up(std::uint32_t slot) {
    const std::uint32_t var = heap_[slot];
    while (slot > 0) {
      const std::uint32_t parent = (slot - 1) / 2;
      if (!before_(var, heap_[parent])) break;
      place(slot, heap_[parent]);
      slot = parent;
    }
    place(slot, var);
  }
  void sift_down(std::uint32_t slot) {
    const std::uint32_t var = heap_[slot];
    const auto count = static_cast<std::uint32_t>(heap_.size());
    while (true) {
      std::uint32_t child = 2 * slot + 1;
      if (child >= count) break;
      if (child + 1 < count && before_(heap_[child + 1], heap_[child])) ++child;
      if (!before_(heap_[child], var)) break;
      place(slot, heap_[child]);
      slot = child;
    }
    place(slot, var);
  }
  void insert(std::uint32_t var) {
    heap_.push_back(var);
    position_[var] = static_cast<std::uint32_t>(heap_.size() - 1);
    sift_up(position_[var]);
  }
  void erase(std::uint32_t var) {
    const std::uint32_t slot = position_[var];
    const std::uint32_t last = heap_.back();
    heap_.pop_back();
    position_[var] = absent;
    if (last != var) {
      place(slot, last);
      sift_up(slot);
      sift_down(position_[last]);
    }
  }

  Before before_;
  std::vector<std::uint32_t> heap_;
  std::vector<std::uint32_t> position_;
};

}  // namespace

std::unique_ptr<VariableOrdering> make_builtin_ordering(VariableOrder order, const Model& model) {
  switch (order) {
    case VariableOrder::input:
      return std::make_unique<InputOrdering>();
    case VariableOrder::smallest_domain:
      return std::make_unique<HeapOrdering<SmallestDomainFirst>>(model);
    case VariableOrder::domain_over_degree:
      return std::make_unique<HeapOrdering<SmallestDomainOverDegreeFirst>>(model);
    case VariableOrder::custom:
      break;
  }
  throw std::invalid_argument("csp: VariableOrder::custom has no built-in implementation");
}

}  // namespace csp::detail
