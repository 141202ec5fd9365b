// SPDX-License-Identifier: GPL-3.0-or-later
// poisson_segment: the package's command-line tool. Options, read, one library call, write;
// several meshes in batch mode.

#include "batch.h"
#include "options.h"
#include "report.h"
#include "segment_mesh.h"

#include <iostream>
#include <new>

int main(int argc, char** argv)
{
  using namespace poisson_segment;
  Options o;
  try {
    o = parse(argc, argv);
  } catch(const Usage_error& e) {
    std::cerr << "poisson_segment: " << e.what() << "\n(see poisson_segment --help)\n";
    return 2;
  }
  try {
    if(o.batch) return run_batch(o);
    const Mesh_result r = segment_mesh(o);
    print_notes(o, r, std::cerr);
    std::cout << (o.json ? json_report(o, r).str() : text_report(o, r)) << std::endl;
    return 0;
  } catch(const Usage_error& e) {
    std::cerr << "poisson_segment: " << e.what() << "\n(see poisson_segment --help)\n";
    return 2;
  } catch(const std::bad_alloc&) {
    std::cerr << "poisson_segment: out of memory (lower --resolution)\n";
  } catch(const std::exception& e) {
    std::cerr << "poisson_segment: " << tools::message_with_flag(e) << '\n';
  }
  return 1;
}
