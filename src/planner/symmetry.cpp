#include "planner/symmetry.hpp"

#include <algorithm>
#include <numeric>
#include <set>

namespace midas::planner {
namespace {

std::uint64_t hash_terms(const std::vector<int>& t) {
  std::uint64_t h = 1469598103934665603ull;
  for (int x : t) h = (h ^ static_cast<std::uint64_t>(x + 1)) * 1099511628211ull;
  return h;
}

using AtomSet = std::vector<std::vector<int>>;  // sorted

// Each atom as predicate, negated flag, objects.
AtomSet atoms_of(const std::vector<pddl::Atom>& atoms, const std::vector<char>* negated = nullptr) {
  AtomSet out;
  for (std::size_t i = 0; i < atoms.size(); ++i) {
    std::vector<int> t{atoms[i].predicate, negated && (*negated)[i] ? 1 : 0};
    for (const auto& a : atoms[i].args) t.push_back(a.index);
    out.push_back(std::move(t));
  }
  std::sort(out.begin(), out.end());
  return out;
}

// A set of atoms (terms from index `first` on are objects) with, per object, the atoms that
// mention it, so that exchanging two objects is checked on their own atoms only.
class AtomIndex {
 public:
  AtomIndex(const AtomSet& atoms, std::size_t first, std::size_t objects)
      : atoms_(atoms), first_(first), mentioning_(objects) {
    for (std::size_t k = 0; k < atoms_.size(); ++k)
      for (std::size_t i = first_; i < atoms_[k].size(); ++i)
        if (mentioning_[atoms_[k][i]].empty() || mentioning_[atoms_[k][i]].back() != static_cast<int>(k))
          mentioning_[atoms_[k][i]].push_back(static_cast<int>(k));
  }

  std::size_t mentions(int o) const { return mentioning_[o].size(); }

  // Whether exchanging a and b maps the set onto itself: the atoms that mention neither stay
  // as they are, and the exchange is a bijection, so it suffices that each image of an atom
  // mentioning a or b is in the set.
  bool invariant_under_swap(int a, int b) const {
    for (int o : {a, b})
      for (int k : mentioning_[o]) {
        image_ = atoms_[k];
        for (std::size_t i = first_; i < image_.size(); ++i) image_[i] = image_[i] == a ? b : image_[i] == b ? a : image_[i];
        if (!std::binary_search(atoms_.begin(), atoms_.end(), image_)) return false;
      }
    return true;
  }

 private:
  const AtomSet& atoms_;  // sorted
  std::size_t first_;
  std::vector<std::vector<int>> mentioning_;
  mutable std::vector<int> image_;
};

// Objects compared with at most this many candidate classes each: detection stays cheap on
// large maps whose many waypoints look alike but are not interchangeable.
constexpr std::size_t kMaxComparisons = 64;

}  // namespace

ObjectSymmetry::ObjectSymmetry(const pddl::Domain& d, const pddl::Problem& p, const Task& task)
    : task_(task), words_((task.num_facts() + 63) / 64), class_of_(p.objects.size(), -1) {
  AtomSet init = atoms_of(p.init);
  std::vector<pddl::Atom> goal_atoms;
  std::vector<char> goal_negated;
  for (const auto& lit : p.goal) {
    goal_atoms.push_back(lit.atom);
    goal_negated.push_back(lit.negated);
  }
  AtomSet goal = atoms_of(goal_atoms, &goal_negated);
  AtomSet values;
  for (const auto& [key, value] : p.function_values) {
    std::vector<int> t{key.function, static_cast<int>(value & 0x7fffffff), static_cast<int>(value >> 31)};
    t.insert(t.end(), key.args.begin(), key.args.end());
    values.push_back(std::move(t));
  }
  std::sort(values.begin(), values.end());
  const std::size_t n = p.objects.size();
  AtomIndex init_index(init, 2, n), goal_index(goal, 2, n), value_index(values, 3, n);
  auto symmetric = [&](int a, int b) {
    return init_index.invariant_under_swap(a, b) && goal_index.invariant_under_swap(a, b) &&
           value_index.invariant_under_swap(a, b);
  };
  // Objects that could be exchanged at all: not a constant (actions name those), and the same
  // types and number of mentions in init, goal and function values.
  auto alike = [&](int a, int b) {
    return p.objects[a].types == p.objects[b].types && init_index.mentions(a) == init_index.mentions(b) &&
           goal_index.mentions(a) == goal_index.mentions(b) && value_index.mentions(a) == value_index.mentions(b);
  };
  std::vector<std::vector<int>> groups;
  for (int o = static_cast<int>(d.constants.size()); o < static_cast<int>(n); ++o) {
    bool placed = false;
    std::size_t compared = 0;
    for (auto& g : groups) {
      int rep = g[0];
      if (!alike(rep, o)) continue;
      if (++compared > kMaxComparisons) break;
      if (symmetric(rep, o)) {
        g.push_back(o);
        placed = true;
        break;
      }
    }
    if (!placed) groups.push_back({o});
  }
  for (auto& g : groups) {
    if (g.size() < 2) continue;
    for (int o : g) class_of_[o] = static_cast<int>(classes_.size());
    classes_.push_back(g);
  }
  for (int f = 0; f < task.num_facts(); ++f) fact_index_[hash_terms(task.fact_terms[f])].push_back(f);
}

int ObjectSymmetry::find_fact(const std::vector<int>& terms) const {
  auto it = fact_index_.find(hash_terms(terms));
  if (it == fact_index_.end()) return -1;
  for (int f : it->second)
    if (task_.fact_terms[f] == terms) return f;
  return -1;
}

bool ObjectSymmetry::canonicalize(const Word* state, Word* out, std::vector<int>& permutation) {
  permutation.resize(class_of_.size());
  std::iota(permutation.begin(), permutation.end(), 0);
  facts_of_state_.clear();
  for (int w = 0; w < words_; ++w) {
    Word bits = state[w];
    while (bits) {
      facts_of_state_.push_back(w * 64 + __builtin_ctzll(bits));
      bits &= bits - 1;
    }
  }
  // An object's signature: the facts it takes part in, with every object of a class replaced by
  // the class (so the signature does not depend on how the other classes are ordered).
  signatures_.resize(class_of_.size());
  for (const auto& c : classes_)
    for (int o : c) signatures_[o].clear();
  for (int f : facts_of_state_) {
    const auto& t = task_.fact_terms[f];
    for (std::size_t i = 1; i < t.size(); ++i) {
      if (class_of_[t[i]] < 0) continue;
      std::int64_t code = static_cast<std::int64_t>(t[0]) * 16 + static_cast<std::int64_t>(i);
      for (std::size_t j = 1; j < t.size(); ++j) {
        if (j == i) continue;
        int other = class_of_[t[j]] >= 0 ? -1 - class_of_[t[j]] : t[j];
        code = code * 1000003 + other;
      }
      signatures_[t[i]].push_back(code);
    }
  }
  for (const auto& c : classes_) {
    for (int o : c) std::sort(signatures_[o].begin(), signatures_[o].end());
    order_.assign(c.begin(), c.end());
    std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) { return signatures_[a] < signatures_[b]; });
    for (std::size_t i = 0; i < c.size(); ++i) permutation[order_[i]] = c[i];
  }
  std::fill(out, out + words_, 0);
  for (int f : facts_of_state_) {
    terms_ = task_.fact_terms[f];
    for (std::size_t i = 1; i < terms_.size(); ++i) terms_[i] = permutation[terms_[i]];
    int image = find_fact(terms_);
    if (image < 0) {
      std::copy(state, state + words_, out);
      std::iota(permutation.begin(), permutation.end(), 0);
      return false;
    }
    set(out, image);
  }
  return true;
}

}  // namespace midas::planner
