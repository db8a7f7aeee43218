// The one parameter table: every tunable value is declared once (name, unit, default, range,
// help). Scenario files, `--set` overrides, the resolved-file writer, the script API and the
// ImGui panel all read these declarations (docs/architecture.md, "Parameters").
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace bs {

enum class ParamKind {
  Real,    // double within [min, max]
  Int,     // integer within [min, max]
  Bool,    //
  Choice,  // string from a fixed list
  Text,    // free string (file names, folders)
  Vec,     // array of `length` reals, each within [min, max]
  Mat3,    // 3x3 array of reals
  Depth,   // "infinite" or a real within [min, max]
  VecOrWord,  // a Vec as above, or one of the words in `choices` (initial.position = "auto")
};

// double for Real/Depth (+inf = "infinite"), int64 for Int, bool, string for Choice/Text,
// vector<double> for Vec (length n) and Mat3 (row-major, 9 values); VecOrWord holds a string
// (one of its choices) or a vector<double>.
using ParamValue = std::variant<double, std::int64_t, bool, std::string, std::vector<double>>;

struct ParamSpec {
  std::string key;  // "section.name" (sections may nest: "render.camera.azimuth_deg")
  ParamKind kind = ParamKind::Real;
  std::string unit;  // "" for dimensionless
  ParamValue def;
  double min = -1e300;
  double max = 1e300;
  std::vector<std::string> choices;  // Choice, VecOrWord (its words)
  int length = 0;                    // Vec, VecOrWord
  std::string help;

  std::string section() const;  // everything before the last '.'
  std::string name() const;     // after the last '.'
  std::string range_text() const;
};

class ParamTable {
 public:
  void add(ParamSpec spec);
  const ParamSpec* find(const std::string& key) const;
  const std::vector<ParamSpec>& all() const { return specs_; }
  bool is_section(const std::string& prefix) const;
  // Closest declared key by edit distance (for "did you mean").
  std::string closest(const std::string& key) const;
  // The nearest section name ("waves" for "wave", "hydro.bim" for "hydro.bin"), "" if none.
  std::string closest_section(const std::string& section) const;

  // The table with every buoyscope parameter (built once).
  static const ParamTable& global();

 private:
  std::vector<ParamSpec> specs_;
  std::map<std::string, size_t> index_;
};

// Parameter groups: each layer declares the parameters it owns in a group and registers the group
// from its own folder (a registration file, linked into every program that links the layer; see
// docs/architecture.md "Registrations"). ParamTable::global() declares the groups in the order of
// their rank, so the table (and every scenario.resolved.toml) is the same in every program.
//   rank   0 core (environment, waves, hull shape and mass, pendulum, PTO, ..., markers)
//         10 physics (hydro.model and the built-in models)   20 geometry (hull panelling, mesh)
//         30 hydro   40 bim   90 render   (a model's own group: rank of its layer + 1..9)
struct ParamGroup {
  int rank = 0;
  std::string name;
  void (*declare)(ParamTable&) = nullptr;
};
// Register a group. Must happen before the first ParamTable::global() (static initialization);
// later registrations throw std::logic_error.
void register_param_group(const ParamGroup& group);
const std::vector<ParamGroup>& param_groups();  // in rank order

// The core layer's own groups.
void declare_core_params(ParamTable& t);
void declare_render_params(ParamTable& t);

// A scenario: a complete set of parameter values (every key of the table has one), with where
// each came from (Python: buoyscope.Scenario).
class Scenario {
 public:
  explicit Scenario(const ParamTable& table = ParamTable::global());

  // Read a TOML scenario file; values not in the file keep their defaults. Throws InputError
  // naming the file, line, key and allowed range.
  static Scenario load_file(const std::string& path,
                            const ParamTable& table = ParamTable::global());
  static Scenario load_string(const std::string& toml_text, const std::string& source_name,
                              const ParamTable& table = ParamTable::global());

  // `key=value` with TOML value syntax (bare words accepted for string parameters).
  void apply_override(const std::string& assignment);
  // Set `key` from a value in TOML syntax ("0.8", "\"linear\"", "[0, 0, -0.1]"), validated like a
  // scenario file's; origin is used in messages (e.g. "sweep.toml:12").
  void set_toml(const std::string& key, const std::string& toml_value, const std::string& origin);
  // Set one value (validated against the declaration); origin is used in messages.
  void set(const std::string& key, const ParamValue& v, const std::string& origin = "api");
  void set_real(const std::string& key, double v, const std::string& origin = "api") {
    set(key, ParamValue(v), origin);
  }

  double real(const std::string& key) const;
  std::int64_t integer(const std::string& key) const;
  bool flag(const std::string& key) const;
  const std::string& text(const std::string& key) const;
  const std::vector<double>& vec(const std::string& key) const;
  // A VecOrWord parameter's word ("" when it holds numbers).
  std::string word(const std::string& key) const;
  const ParamValue& value(const std::string& key) const;
  std::string origin(const std::string& key) const;
  bool is_default(const std::string& key) const;
  const ParamTable& table() const { return *table_; }

  // Every value, defaults included, as a TOML document that load_string() reads back exactly.
  // with_help = false leaves out the header and every parameter's help comment: the values
  // alone, what a finished sweep case is identified by (a reworded help text is no change).
  std::string to_toml(bool with_help = true) const;
  void write_file(const std::string& path) const;

  // The value formatted in TOML syntax.
  static std::string format_value(const ParamSpec& spec, const ParamValue& v);

 private:
  const ParamSpec& spec_or_throw(const std::string& key) const;
  const ParamTable* table_;
  std::map<std::string, ParamValue> values_;
  std::map<std::string, std::string> origins_;
};

}  // namespace bs
