#pragma once
// Three-component vectors of lane values, the arithmetic the contact law is written in: V is a
// double (one contact, lanes_scalar.hpp) or a vector register of several contacts
// (lanes_avx2.hpp, lanes_avx512.hpp). Plain operators only, so that every width does the same
// IEEE operations in the same order.

namespace gs::dem {

template <class V>
struct V3 {
  V x, y, z;
};

template <class V>
[[gnu::always_inline]] inline V3<V> sub3(const V3<V>& a, const V3<V>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class V>
[[gnu::always_inline]] inline V3<V> add3(const V3<V>& a, const V3<V>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class V>
[[gnu::always_inline]] inline V3<V> scale3(V s, const V3<V>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
/// Same association as Eigen's dot / squaredNorm for three terms: (a.x b.x + a.y b.y) + a.z b.z.
template <class V>
[[gnu::always_inline]] inline V dot3(const V3<V>& a, const V3<V>& b) {
  return (a.x * b.x + a.y * b.y) + a.z * b.z;
}
template <class V>
[[gnu::always_inline]] inline V3<V> cross3(const V3<V>& a, const V3<V>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

}  // namespace gs::dem
