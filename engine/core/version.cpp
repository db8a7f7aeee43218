#include "core/version.hpp"

#include "buoyscope_provenance.hpp"
#include "core/quote.hpp"

namespace bs {

const Provenance& provenance() {
  static const Provenance p{"buoyscope", BUOYSCOPE_PROVENANCE_VERSION, BUOYSCOPE_PROVENANCE_COMMIT,
                            BUOYSCOPE_PROVENANCE_BUILD_TYPE};
  return p;
}

std::string provenance_json() {
  const Provenance& p = provenance();
  return "{\"program\": " + quote_string(p.program) + ", \"version\": " + quote_string(p.version) +
         ", \"commit\": " + quote_string(p.commit) +
         ", \"build_type\": " + quote_string(p.build_type) + "}";
}

std::string provenance_line() {
  const Provenance& p = provenance();
  return p.program + " " + p.version + " (commit " + p.commit + ", " + p.build_type + ")";
}

}  // namespace bs
