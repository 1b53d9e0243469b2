#include "params.h"

#include <fast_float/fast_float.h>

#include <cmath>
#include <cstdio>

#include "error.h"

namespace holo {

std::string ParamDecl::format(double value) const {
  if (std::isnan(value)) return "auto";
  if (is_choice()) {
    const size_t i = static_cast<size_t>(value);
    return i < choices.size() ? choices[i] : "?";
  }
  char buf[64];
  if (integer)
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(value));
  else
    std::snprintf(buf, sizeof buf, "%g", value);
  return buf;
}

std::string ParamDecl::describe_range() const {
  if (is_choice()) {
    std::string s;
    for (size_t i = 0; i < choices.size(); ++i) s += (i ? " | " : "") + choices[i];
    return s + " (default " + format(def) + ")";
  }
  return format(def) + (unit.empty() ? "" : " " + unit) + " [" + format(min) + " .. " +
         format(max) + "]" + (allows_auto ? " or auto" : "");
}

ParamDecl real_param(std::string id, std::string label, std::string unit, double min, double max,
                     double def, std::string help) {
  ParamDecl d;
  d.id = std::move(id);
  d.label = std::move(label);
  d.unit = std::move(unit);
  d.min = min;
  d.max = max;
  d.def = def;
  d.help = std::move(help);
  return d;
}

ParamDecl int_param(std::string id, std::string label, double min, double max, double def,
                    std::string help) {
  ParamDecl d = real_param(std::move(id), std::move(label), "", min, max, def, std::move(help));
  d.integer = true;
  return d;
}

ParamDecl auto_param(std::string id, std::string label, std::string unit, double min, double max,
                     std::string help) {
  ParamDecl d =
      real_param(std::move(id), std::move(label), std::move(unit), min, max, NAN, std::move(help));
  d.allows_auto = true;
  return d;
}

ParamDecl choice_param(std::string id, std::string label, std::vector<std::string> choices, int def,
                       std::string help) {
  ParamDecl d = real_param(std::move(id), std::move(label), "", 0, double(choices.size() - 1), def,
                           std::move(help));
  d.choices = std::move(choices);
  d.integer = true;
  return d;
}

ParamSet::ParamSet(std::vector<ParamDecl> decls) {
  auto t = std::make_shared<Table>();
  t->decls = std::move(decls);
  for (size_t i = 0; i < t->decls.size(); ++i) {
    if (!t->index.emplace(t->decls[i].id, i).second)
      throw Error("parameter '" + t->decls[i].id + "' declared twice");
    values_.push_back(t->decls[i].def);
  }
  table_ = std::move(t);
}

size_t ParamSet::index_of(const std::string& id) const {
  auto it = table_->index.find(id);
  if (it == table_->index.end())
    throw Error("unknown parameter '" + id + "' (see holorecon --help)");
  return it->second;
}

double ParamSet::get(const std::string& id) const {
  return values_[index_of(id)];
}

const std::string& ParamSet::get_choice(const std::string& id) const {
  const ParamDecl& d = decl(id);
  return d.choices.at(static_cast<size_t>(get(id)));
}

void ParamSet::set(const std::string& id, double value) {
  const ParamDecl& d = decl(id);
  if (std::isnan(value) && d.allows_auto) {
    values_[index_of(id)] = value;
    return;
  }
  if (!std::isfinite(value))
    throw Error("parameter '" + id + "': value is not a finite number" +
                (d.allows_auto ? " (or auto)" : ""));
  if (d.is_choice()) {
    if (value < 0 || value >= double(d.choices.size()) || value != std::floor(value))
      throw Error("parameter '" + id + "': expected one of " + d.describe_range());
  } else if (value < d.min || value > d.max) {
    throw Error("parameter '" + id + "': " + d.format(value) + " is outside [" + d.format(d.min) +
                " .. " + d.format(d.max) + "]");
  }
  if (d.integer && value != std::floor(value))
    throw Error("parameter '" + id + "': expected a whole number");
  values_[index_of(id)] = value;
}

void ParamSet::set_from_string(const std::string& id, const std::string& text) {
  const ParamDecl& d = decl(id);
  for (size_t i = 0; i < d.choices.size(); ++i)
    if (d.choices[i] == text) return set(id, double(i));
  if (text == "auto" && d.allows_auto) return set(id, NAN);
  // Decimal numbers only (`0.05`, `-3`, `5e-2`): fast_float, unlike stod,
  // takes no hex floats, no leading blanks and no locale.
  double v = 0;
  const auto r = fast_float::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
    throw Error("parameter '" + id + "': '" + text + "' is not " +
                (d.is_choice()
                     ? "one of " + d.describe_range()
                     : std::string("a decimal number") + (d.allows_auto ? " or auto" : "")));
  set(id, v);
}

void ParamSet::reset(const std::string& id) {
  set(id, decl(id).def);
}

std::map<std::string, double> ParamSet::changed() const {
  std::map<std::string, double> out;
  for (size_t i = 0; i < decls().size(); ++i)
    if (!same_value(values_[i], decls()[i].def)) out[decls()[i].id] = values_[i];
  return out;
}

bool ParamSet::operator==(const ParamSet& o) const {
  if (values_.size() != o.values_.size()) return false;
  for (size_t i = 0; i < values_.size(); ++i)
    if (!same_value(values_[i], o.values_[i])) return false;
  return true;
}

}  // namespace holo
