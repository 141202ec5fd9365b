// SPDX-License-Identifier: GPL-3.0-or-later
// Transparent huge pages for the tools' heap: the segmentation touches hundreds of megabytes
// of fresh memory once (voxel arrays, the dual graph, Dijkstra's arrays), and on a system whose
// huge pages are "madvise" only, every 4 KiB page costs a fault.

#ifndef CGAL_EXT_TOOLS_HUGE_PAGES_H
#define CGAL_EXT_TOOLS_HUGE_PAGES_H

namespace tools {

/// On glibc 2.35 or later, restarts the program once with the tunables glibc.malloc.hugetlb=1
/// (malloc then asks for transparent huge pages) and glibc.malloc.top_pad=64 MiB (the heap
/// grows by that much at a time), unless the environment already sets the first or
/// CGAL_EXT_NO_HUGE_PAGES is set. Returns only when no restart happened (not Linux, an older
/// glibc, or exec failed): the program then runs as it would have. Call first in main().
void restart_with_huge_pages(char** argv);

} // namespace tools

#endif // CGAL_EXT_TOOLS_HUGE_PAGES_H
