// The cases of a sweep: every combination of the axis points (grid: the first axis varies
// slowest; zip: the i-th value of every axis), each repeated for the perturbation replicas
// (innermost). Case k has the id "c" + k with at least four digits (c0000, c0001, ...): the same
// spec gives the same ids, values and offsets on every machine, rank and task.
//
// A case's scenario: the base file, then [set], then its axis values, then its perturbed values
// (the value so far plus the replica's offset), then output.dir = OUT/cases/<id>. A value that
// its parameter rejects (out of range, wrong type) makes that case invalid with the parameter
// table's message; the other cases are unaffected.
//
// Perturbation offsets are drawn from a counter-based generator (splitmix64 of the seed, the key
// and the replica; normal by Box-Muller), so replica r has the same offset at every axis point
// and nothing depends on the order in which cases run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "sweep/spec.hpp"

namespace bs::sweep {

// One column value of a case (an axis or perturbed key).
struct CaseValue {
  std::string text;  // as the table shows it: a number's shortest exact text, a string's value
  bool numeric = false;
  double number = 0;
};

struct Case {
  std::size_t index = 0;
  std::string id;
  int replica = -1;               // 0.. with perturbations, -1 without
  std::vector<CaseValue> values;  // one per Sweep::keys()
  std::string error;              // not empty: the case's scenario is invalid
};

class Sweep {
 public:
  // Reads the base scenario and applies [set] (InputError naming the sweep file's line).
  Sweep(SweepSpec spec, std::string out_dir);

  const SweepSpec& spec() const { return spec_; }
  const std::string& out_dir() const { return out_; }
  // The columns that vary: axis keys, then perturbed keys that are not axes.
  const std::vector<std::string>& keys() const { return keys_; }
  const std::vector<Case>& cases() const { return cases_; }
  // The case with this id (InputError listing the range otherwise).
  const Case& find(const std::string& id) const;

  std::string case_dir(const Case& c) const { return out_ + "/cases/" + c.id; }
  // The complete scenario of a case; InputError when the case is invalid.
  Scenario scenario(const Case& c) const;

 private:
  // Applies case k's values to s; returns "" or the first error.
  std::string apply(std::size_t k, Scenario& s, Case& c) const;

  SweepSpec spec_;
  std::string out_;
  Scenario base_;
  std::vector<std::string> keys_;
  std::vector<Case> cases_;
};

// The output folder of a sweep when none is given: captures/sweeps/<name of the sweep file>.
std::string default_out_dir(const std::string& spec_path);

// The offset of replica r of a perturbation (deterministic; see above).
double perturbation_offset(const Perturb& p, int replica);

// FNV-1a 64-bit digest of a text, as 16 hex digits (the completion markers record the digest of
// the case's resolved scenario).
std::string digest(const std::string& text);

}  // namespace bs::sweep
