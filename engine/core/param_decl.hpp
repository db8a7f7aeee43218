// Short helpers for declaring parameters in the modules' declare_*_params functions.
#pragma once

#include <limits>

#include "core/params.hpp"

namespace bs::decl {

inline constexpr double kInf = 1e300;

inline void real(ParamTable& t, const std::string& key, const std::string& unit, double def,
                 double min, double max, const std::string& help) {
  ParamSpec s;
  s.key = key;
  s.kind = ParamKind::Real;
  s.unit = unit;
  s.def = def;
  s.min = min;
  s.max = max;
  s.help = help;
  t.add(std::move(s));
}

inline void integer(ParamTable& t, const std::string& key, std::int64_t def, std::int64_t min,
                    std::int64_t max, const std::string& help) {
  ParamSpec s;
  s.key = key;
  s.kind = ParamKind::Int;
  s.def = def;
  s.min = static_cast<double>(min);
  s.max = static_cast<double>(max);
  s.help = help;
  t.add(std::move(s));
}

inline void flag(ParamTable& t, const std::string& key, bool def, const std::string& help) {
  ParamSpec s;
  s.key = key;
  s.kind = ParamKind::Bool;
  s.def = def;
  s.help = help;
  t.add(std::move(s));
}

inline void choice(ParamTable& t, const std::string& key, const std::string& def,
                   std::vector<std::string> choices, const std::string& help) {
  ParamSpec s;
  s.key = key;
  s.kind = ParamKind::Choice;
  s.def = def;
  s.choices = std::move(choices);
  s.help = help;
  t.add(std::move(s));
}

inline void text(ParamTable& t, const std::string& key, const std::string& def,
                 const std::string& help) {
  ParamSpec s;
  s.key = key;
  s.kind = ParamKind::Text;
  s.def = def;
  s.help = help;
  t.add(std::move(s));
}

inline void vec(ParamTable& t, const std::string& key, const std::string& unit,
                std::vector<double> def, double min, double max, const std::string& help) {
  ParamSpec s;
  s.key = key;
  s.kind = ParamKind::Vec;
  s.unit = unit;
  s.length = static_cast<int>(def.size());
  s.def = std::move(def);
  s.min = min;
  s.max = max;
  s.help = help;
  t.add(std::move(s));
}

// Either `length` numbers in [min, max] or one of `words`; the default is words[0].
inline void vec_or_word(ParamTable& t, const std::string& key, const std::string& unit, int length,
                        std::vector<std::string> words, double min, double max,
                        const std::string& help) {
  ParamSpec s;
  s.key = key;
  s.kind = ParamKind::VecOrWord;
  s.unit = unit;
  s.length = length;
  s.def = words.at(0);
  s.choices = std::move(words);
  s.min = min;
  s.max = max;
  s.help = help;
  t.add(std::move(s));
}

inline void mat3(ParamTable& t, const std::string& key, const std::string& unit,
                 std::vector<double> def, double min, double max, const std::string& help) {
  ParamSpec s;
  s.key = key;
  s.kind = ParamKind::Mat3;
  s.unit = unit;
  s.def = std::move(def);
  s.min = min;
  s.max = max;
  s.help = help;
  t.add(std::move(s));
}

inline void depth(ParamTable& t, const std::string& key, double min, double max,
                  const std::string& help) {
  ParamSpec s;
  s.key = key;
  s.kind = ParamKind::Depth;
  s.unit = "m";
  s.def = std::numeric_limits<double>::infinity();
  s.min = min;
  s.max = max;
  s.help = help;
  t.add(std::move(s));
}

}  // namespace bs::decl
