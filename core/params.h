// Parameter declarations. Each stage declares its parameters once; the same
// declarations drive the command line, the params JSON file and the GUI sliders.
#pragma once

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace holo {

struct ParamDecl {
  std::string id;     // "<stage>.<name>", e.g. "walls.distance"
  std::string label;  // short human name for sliders
  std::string unit;   // "m", "deg", "pts/m2", "" ...
  double min = 0, max = 1, def = 0;
  std::string help;                  // one line
  std::vector<std::string> choices;  // non-empty: an enumeration, the value is the index
  bool integer = false;
  bool allows_auto = false;  // NaN means "auto": the stage decides (written "auto")
  bool advanced = false;     // rarely touched: the sliders fold it away under "Advanced"

  std::string stage() const { return id.substr(0, id.find('.')); }
  bool is_choice() const { return !choices.empty(); }
  // "0.03 m [0.005 .. 0.2]" or "pcl | cgal"
  std::string describe_range() const;
  std::string format(double value) const;
};

// Declaration helpers, so stage files read as a table.
ParamDecl real_param(std::string id, std::string label, std::string unit, double min, double max,
                     double def, std::string help);
ParamDecl int_param(std::string id, std::string label, double min, double max, double def,
                    std::string help);
// A real parameter that may also be "auto" (NaN), its default.
ParamDecl auto_param(std::string id, std::string label, std::string unit, double min, double max,
                     std::string help);
ParamDecl choice_param(std::string id, std::string label, std::vector<std::string> choices, int def,
                       std::string help);

// Equal values, "auto" (NaN) included.
inline bool same_value(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

// Current values for a set of declarations, validated on every change. The
// declarations are shared between copies: an undo step copies only the values.
class ParamSet {
 public:
  explicit ParamSet(std::vector<ParamDecl> decls);

  const std::vector<ParamDecl>& decls() const { return table_->decls; }
  const ParamDecl& decl(const std::string& id) const { return decls()[index_of(id)]; }
  bool has(const std::string& id) const { return table_->index.count(id) != 0; }

  double get(const std::string& id) const;
  int get_int(const std::string& id) const { return static_cast<int>(get(id)); }
  const std::string& get_choice(const std::string& id) const;

  // Throws holo::Error naming the parameter when the value is out of range.
  void set(const std::string& id, double value);
  // Accepts numbers and, for choices, the choice name.
  void set_from_string(const std::string& id, const std::string& text);
  void reset(const std::string& id);

  // Values that differ from the defaults.
  std::map<std::string, double> changed() const;

  bool operator==(const ParamSet& o) const;

 private:
  struct Table {
    std::vector<ParamDecl> decls;
    std::map<std::string, size_t> index;
  };
  size_t index_of(const std::string& id) const;  // throws holo::Error for an unknown id
  std::shared_ptr<const Table> table_;
  std::vector<double> values_;
};

}  // namespace holo
