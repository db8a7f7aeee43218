// Shares and packed records; see distribute.hpp.
#include "sweep/distribute.hpp"

#include <stdexcept>

#include "core/error.hpp"

namespace bs::sweep {

std::vector<const Case*> share(const Sweep& sweep, int part, int parts) {
  std::vector<const Case*> out;
  for (const auto& c : sweep.cases())
    if (static_cast<int>(c.index % static_cast<std::size_t>(parts)) == part) out.push_back(&c);
  return out;
}

namespace {

void put(std::string& out, const std::string& field) {
  out += std::to_string(field.size());
  out += ':';
  out += field;
}

std::string take(const std::string& in, std::size_t& at) {
  const std::size_t colon = in.find(':', at);
  if (colon == std::string::npos) throw std::runtime_error("corrupt case records");
  const std::size_t n = std::stoul(in.substr(at, colon - at));
  if (colon + 1 + n > in.size()) throw std::runtime_error("corrupt case records");
  std::string s = in.substr(colon + 1, n);
  at = colon + 1 + n;
  return s;
}

}  // namespace

std::string pack(const std::vector<CaseRecord>& records) {
  std::string out;
  for (const auto& r : records) {
    put(out, r.id);
    put(out, std::to_string(static_cast<int>(r.status)));
    put(out, std::to_string(r.exit_code));
    put(out, r.error);
    put(out, r.summary);
  }
  return out;
}

std::vector<CaseRecord> unpack(const std::string& packed) {
  std::vector<CaseRecord> out;
  std::size_t at = 0;
  while (at < packed.size()) {
    CaseRecord r;
    r.id = take(packed, at);
    const int st = std::stoi(take(packed, at));
    if (st < 0 || st > 2) throw std::runtime_error("corrupt case records");
    r.status = static_cast<Status>(st);
    r.exit_code = std::stoi(take(packed, at));
    r.error = take(packed, at);
    r.summary = take(packed, at);
    out.push_back(std::move(r));
  }
  return out;
}

int exit_status(const std::vector<CaseRecord>& records) {
  bool pending = false;
  for (const auto& r : records) {
    if (r.status == Status::failed) return r.exit_code ? r.exit_code : kExitInternal;
    pending = pending || r.status == Status::pending;
  }
  return pending ? kExitPending : kExitOk;
}

}  // namespace bs::sweep
