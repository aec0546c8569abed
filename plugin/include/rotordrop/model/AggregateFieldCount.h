#pragma once
// The number of members of an aggregate struct, found at compile time by
// asking how many initializers its brace initialisation accepts (the
// technique Boost.PFR uses; Debian 12's Boost 1.74 predates PFR). The model
// comparison holds its per-member code to this count, so that a member added
// to a description without its comparison is a loud error, not a silently
// uncompared value. Valid for the description structs: aggregates without
// base classes or C arrays.

#include <cstddef>
#include <type_traits>
#include <utility>

namespace rotordrop::detail {

/// Converts to any member type, so T{AnyMember{}...} is well-formed exactly
/// when T has at least that many members.
struct AnyMember {
  template <class T>
  constexpr operator T() const;  // never defined: only used unevaluated
};

template <class T, class Indices, class = void>
struct AcceptsInitializers : std::false_type {};
template <class T, std::size_t... I>
struct AcceptsInitializers<T, std::index_sequence<I...>,
                           std::void_t<decltype(T{(void(I), AnyMember{})...})>> : std::true_type {};

template <class T, std::size_t N>
constexpr std::size_t aggregateFieldCountFrom() {
  if constexpr (N > 128) return N;  // a bound on the search, far above any description
  else if constexpr (AcceptsInitializers<T, std::make_index_sequence<N + 1>>::value)
    return aggregateFieldCountFrom<T, N + 1>();
  else return N;
}

template <class T>
constexpr std::size_t aggregateFieldCount() {
  static_assert(std::is_aggregate_v<T>, "only an aggregate's members can be counted");
  return aggregateFieldCountFrom<T, 0>();
}

}  // namespace rotordrop::detail
