// A stage's typed options bound to their parameter declarations. Each field is
// named once, with its label, unit, range and help; its default is the
// struct's own initializer. The table gives the declarations (CLI, params
// file, sliders) and reads a ParamSet back into the struct, so stages use
// `o.distance`, never a parameter name as a string.
#pragma once

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "params.h"

namespace holo {

template <class T>
struct OptionField {
  ParamDecl decl;  // id without the stage prefix until the table adds it
  std::function<void(T&, double)> set;
};

template <class T>
class OptionTable {
 public:
  OptionTable(const std::string& stage, std::vector<OptionField<T>> fields)
      : fields_(std::move(fields)) {
    for (auto& f : fields_) {
      f.decl.id = stage + "." + f.decl.id;
      decls_.push_back(f.decl);
    }
  }
  const std::vector<ParamDecl>& decls() const { return decls_; }
  T read(const ParamSet& ps) const {
    T o;
    for (const auto& f : fields_) f.set(o, ps.get(f.decl.id));
    return o;
  }

 private:
  std::vector<OptionField<T>> fields_;
  std::vector<ParamDecl> decls_;
};

// Field helpers, so an options table reads as a table.
namespace opt {

template <class T>
OptionField<T> real(double T::*field, std::string name, std::string label, std::string unit,
                    double min, double max, std::string help) {
  return {real_param(std::move(name), std::move(label), std::move(unit), min, max, T{}.*field,
                     std::move(help)),
          [field](T& o, double v) { o.*field = v; }};
}

// A real in a group of the options (o.group.field): a small algorithm's own
// options struct, kept whole in the stage's.
template <class T, class G>
OptionField<T> real(G T::*group, double G::*field, std::string name, std::string label,
                    std::string unit, double min, double max, std::string help) {
  return {real_param(std::move(name), std::move(label), std::move(unit), min, max,
                     T{}.*group.*field, std::move(help)),
          [group, field](T& o, double v) { o.*group.*field = v; }};
}

template <class T, class I>
requires std::is_integral_v<I> OptionField<T> integer(I T::*field, std::string name,
                                                      std::string label, double min, double max,
                                                      std::string help) {
  return {
      int_param(std::move(name), std::move(label), min, max, double(T{}.*field), std::move(help)),
      [field](T& o, double v) { o.*field = static_cast<I>(v); }};
}

// An integer in a group of the options (o.group.field).
template <class T, class G, class I>
requires std::is_integral_v<I> OptionField<T> integer(G T::*group, I G::*field, std::string name,
                                                      std::string label, double min, double max,
                                                      std::string help) {
  return {int_param(std::move(name), std::move(label), min, max, double(T{}.*group.*field),
                    std::move(help)),
          [group, field](T& o, double v) { o.*group.*field = static_cast<I>(v); }};
}

// The fields of one group of the options, declared without naming the group
// at each: `const auto g = opt::group(&O::cells); g.real(&CellOptions::x, ...)`.
template <class T, class G>
struct GroupFields {
  G T::*group;
  OptionField<T> real(double G::*field, std::string name, std::string label, std::string unit,
                      double min, double max, std::string help) const {
    return opt::real(group, field, std::move(name), std::move(label), std::move(unit), min, max,
                     std::move(help));
  }
  template <class I>
  OptionField<T> integer(I G::*field, std::string name, std::string label, double min, double max,
                         std::string help) const {
    return opt::integer(group, field, std::move(name), std::move(label), min, max, std::move(help));
  }
};

template <class T, class G>
GroupFields<T, G> group(G T::*g) {
  return {g};
}

// A real that may be "auto": empty while auto.
template <class T>
OptionField<T> real_or_auto(std::optional<double> T::*field, std::string name, std::string label,
                            std::string unit, double min, double max, std::string help) {
  return {auto_param(std::move(name), std::move(label), std::move(unit), min, max, std::move(help)),
          [field](T& o, double v) {
            o.*field = std::isnan(v) ? std::nullopt : std::optional<double>(v);
          }};
}

// An enumeration: `choices` names the enum's values in order (0, 1, ...).
template <class T, class E>
requires std::is_enum_v<E> OptionField<T> choice(E T::*field, std::string name, std::string label,
                                                 std::vector<std::string> choices,
                                                 std::string help) {
  return {choice_param(std::move(name), std::move(label), std::move(choices),
                       static_cast<int>(T{}.*field), std::move(help)),
          [field](T& o, double v) { o.*field = static_cast<E>(static_cast<int>(v)); }};
}

}  // namespace opt
}  // namespace holo
