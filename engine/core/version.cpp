#include "core/version.hpp"

#include "buoyscope_provenance.hpp"

namespace bs {

const Provenance& provenance() {
  static const Provenance p{"buoyscope", BUOYSCOPE_PROVENANCE_VERSION, BUOYSCOPE_PROVENANCE_COMMIT,
                            BUOYSCOPE_PROVENANCE_BUILD_TYPE};
  return p;
}

std::string provenance_line() {
  const Provenance& p = provenance();
  return p.program + " " + p.version + " (commit " + p.commit + ", " + p.build_type + ")";
}

}  // namespace bs
