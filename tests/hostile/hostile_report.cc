// A custom audit binary whose implementation has a hostile name (C++
// registration does not restrict names, plugins' do): every report format
// must escape it for its medium. ./hostile_report audit --impl '<*' --html r.html
#include "commands.h"
#include "impl/registry.h"

int main(int argc, char** argv) {
  polyaudit::Impl hostile = *polyaudit::find_impl("crossing-parity/double");
  hostile.name = "<img src=x onerror=\"document.title='pwned'\"><script>document.title='pwned'</script>\x01";
  hostile.algorithm = hostile.name;
  polyaudit::register_implementation(hostile);
  return polyaudit::cli::run(argc, argv);
}
