// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/huge_pages.h>

#include <cstdlib>
#include <string>

#if defined(__linux__) && defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 35))
#include <unistd.h>
#define CGAL_EXT_TOOLS_HUGE_PAGES 1
#endif

namespace tools {

void restart_with_huge_pages(char** argv)
{
#ifdef CGAL_EXT_TOOLS_HUGE_PAGES
  if(std::getenv("CGAL_EXT_NO_HUGE_PAGES") != nullptr) return;
  const char* current = std::getenv("GLIBC_TUNABLES");
  const std::string tunables = current ? current : "";
  if(tunables.find("glibc.malloc.hugetlb") != std::string::npos) return; // already set: no loop
  // The heap grows 64 MiB at a time: grown by the default 128 KiB, it was extended (and its
  // fresh huge pages faulted in) hundreds of times per run, a quarter of the time on a mesh of
  // a few thousand faces (PSB 125: 59 -> 43 ms; PSB 305: 0.89 -> 0.81 s; 3-5 MB more resident).
  const std::string value =
      (tunables.empty() ? "" : tunables + ":") + "glibc.malloc.hugetlb=1:glibc.malloc.top_pad=67108864";
  if(setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // exec failed: undo, and run in this process.
  if(current) setenv("GLIBC_TUNABLES", current, 1);
  else unsetenv("GLIBC_TUNABLES");
#else
  (void)argv;
#endif
}

} // namespace tools
