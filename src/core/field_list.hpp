#pragma once
// A struct's stored members named once: GS_FIELDS(f, obj, a, b, c) expands to
//   f("a", obj.a); f("b", obj.b); f("c", obj.c);
// so that every writer and reader that walks a record (JSON, HDF5 attributes, table columns,
// cache keys) uses the member's own name as its key and cannot spell it two ways. A member
// stored under another name, or through an adapter, is written out by hand beside the list.
//
// The expansion is the C++20 __VA_OPT__ recursion: GS_FIELDS_EXPAND rescans its argument 4 x 4 x 4
// times, which expands lists of more than 80 members (the largest record here has 14); a longer
// list fails to compile, so a list is never cut short silently.

#include <concepts>
#include <type_traits>

#define GS_FIELDS_PARENS ()
#define GS_FIELDS_EXPAND(...) \
  GS_FIELDS_EXPAND3(GS_FIELDS_EXPAND3(GS_FIELDS_EXPAND3(GS_FIELDS_EXPAND3(__VA_ARGS__))))
#define GS_FIELDS_EXPAND3(...) \
  GS_FIELDS_EXPAND2(GS_FIELDS_EXPAND2(GS_FIELDS_EXPAND2(GS_FIELDS_EXPAND2(__VA_ARGS__))))
#define GS_FIELDS_EXPAND2(...) \
  GS_FIELDS_EXPAND1(GS_FIELDS_EXPAND1(GS_FIELDS_EXPAND1(GS_FIELDS_EXPAND1(__VA_ARGS__))))
#define GS_FIELDS_EXPAND1(...) __VA_ARGS__

#define GS_FIELDS_ONE(f, obj, member, ...) \
  f(#member, (obj).member);                \
  __VA_OPT__(GS_FIELDS_AGAIN GS_FIELDS_PARENS(f, obj, __VA_ARGS__))
#define GS_FIELDS_AGAIN() GS_FIELDS_ONE

#define GS_FIELDS(f, obj, ...) __VA_OPT__(GS_FIELDS_EXPAND(GS_FIELDS_ONE(f, obj, __VA_ARGS__)))

// Declares `fields(obj, f)` for a record whose stored members are exactly the listed ones, the
// form the record walkers look for; `obj` may be const (a writer) or not (a reader).
#define GS_DESCRIBE(Type, ...)                          \
  template <class Obj, class F>                         \
  requires std::same_as<std::remove_const_t<Obj>, Type> \
  void fields(Obj& obj, F&& f) {                        \
    GS_FIELDS(f, obj, __VA_ARGS__)                      \
  }
