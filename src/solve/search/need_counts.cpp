#include "need_counts.hpp"

namespace dartplan::solve::search {

using ground::AtomId;

void NeedCounts::rebase(const State& s) {
  const IdVector<MacroId, MacroAction>& macros = task_.macros();
  reference_.assign(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(task_.atom_words()));
  reference_counts_.resize(macros.size());
  for (const MacroId m : macros.ids()) reference_counts_[m] = static_cast<std::uint32_t>(macros[m].relaxed_needs.size());
  const std::size_t atoms = task_.task().atoms.size();
  for (std::size_t word = 0; word < task_.atom_words(); ++word) {
    for (std::uint64_t bits = reference_[word]; bits != 0; bits &= bits - 1) {
      const AtomId a{word * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))};
      if (a.index() >= atoms) break;
      for (const MacroId m : task_.needing(a)) --reference_counts_[m];
    }
  }
}

void NeedCounts::lacking(const State& s, IdVector<MacroId, std::uint32_t>& out) {
  const std::size_t atoms = task_.task().atoms.size();
  differing_.clear();
  bool far = reference_.empty();
  for (std::size_t word = 0; word < task_.atom_words() && !far; ++word) {
    for (std::uint64_t bits = s[word] ^ reference_[word]; bits != 0; bits &= bits - 1) {
      const AtomId a{word * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))};
      if (a.index() >= atoms) break;
      differing_.push_back(a);
    }
    far = differing_.size() > kRebaseAfter;
  }
  if (far) {
    rebase(s);
    differing_.clear();
  }
  out = reference_counts_;
  for (const AtomId a : differing_) {
    const bool now_true = test(s, a);
    for (const MacroId m : task_.needing(a)) {
      if (now_true) {
        --out[m];
      } else {
        ++out[m];
      }
    }
  }
  for (const AtomId a : task_.numeric_facts_holding(s)) {
    for (const MacroId m : task_.needing(a)) --out[m];
  }
}

}  // namespace dartplan::solve::search
