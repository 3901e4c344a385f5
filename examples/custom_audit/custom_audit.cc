// A program that audits its own code through polyaudit's C++ API alone
// (<polyaudit/audit.h>, linked as polyaudit::polyaudit): the test lives in
// a plugin library (mine.c, the C ABI of <polyaudit/plugin.h>), the audit
// runs in-process, and the program reads the buckets off the report.
//   ./custom_audit build/examples/libmine_halfspace.so [CASES]
#include <cstdio>
#include <string>

#include <polyaudit/audit.h>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s PLUGIN_LIBRARY [CASES]\n", argv[0]);
    return 2;
  }
  polyaudit::AuditRequest rq;
  rq.plugins = {std::string(argv[1]) + ":halfspace_eps"};
  rq.cases = argc > 2 ? std::stoull(argv[2]) : 20000;
  rq.seed = 1;
  const polyaudit::AuditReport r = polyaudit::audit(rq);
  if (r.status != polyaudit::AuditReport::Status::ok) {
    std::fprintf(stderr, "custom_audit: %s\n", r.error.c_str());
    return r.exit_code();
  }
  for (const polyaudit::AuditTarget& t : r.targets)
    std::printf("%s on %s: %llu cases, %llu mismatches\n", t.implementation.c_str(), t.test.c_str(),
                static_cast<unsigned long long>(t.cases), static_cast<unsigned long long>(t.mismatches));
  for (const polyaudit::AuditBucket& b : r.buckets)
    std::printf("  bucket %s x%llu  %s  witness %s %s\n", b.id.c_str(), static_cast<unsigned long long>(b.count),
                b.label.c_str(), b.witness.token.c_str(), b.witness.case_json.c_str());
  return r.exit_code();
}
