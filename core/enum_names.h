// Names of enumerations for files, scripts and messages, from one table each.
#pragma once

#include <string>
#include <utility>

#include "error.h"

namespace holo {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

template <class E, size_t N>
const char* name_in(const EnumName<E> (&table)[N], E value) {
  for (const auto& e : table)
    if (e.value == value) return e.name;
  return table[0].name;
}

// Throws holo::Error "<what> is a, b or c, not 'word'".
template <class E, size_t N>
E parse_in(const EnumName<E> (&table)[N], const std::string& word, const char* what) {
  std::string names;
  for (size_t i = 0; i < N; ++i) {
    if (word == table[i].name) return table[i].value;
    names += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(table[i].name);
  }
  throw Error(std::string(what) + " is " + names + ", not '" + word + "'");
}

}  // namespace holo
