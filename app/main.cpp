// shellsph: one executable for the desktop GUI and the headless command line.
//   shellsph                 open the GUI
//   shellsph gui [FILE]      open the GUI (on FILE)
//   shellsph FILE            same as `shellsph gui FILE` when FILE is an existing file
//   shellsph CMD [ARGS...]   run a headless command (see --help)
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <malloc.h>
#include <omp.h>
#include <string>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/commands.hpp"
#include "core/version.hpp"
#if SHELLSPH_HAS_GUI
#include "app/ui_module.hpp"
#endif

namespace shellsph::app {
namespace {

using CommandFn = int (*)(int, char**);

struct Command {
  const char* name;
  const char* usage;
  const char* summary;
  CommandFn fn;
  bool needs_gui_libraries;  // gui and render need Qt / VTK, absent with SHELLSPH_GUI=OFF
  bool headless;
};

#if !SHELLSPH_HAS_GUI
int no_gui(int, char** argv) {
  std::fprintf(stderr,
               "shellsph %s: this build of ShellSPH has no GUI or rendering "
               "(configured with -DSHELLSPH_GUI=OFF)\n",
               argv[0]);
  return kExitUnavailable;
}
int cmd_gui(int argc, char** argv) {
  return no_gui(argc, argv);
}
int cmd_render(int argc, char** argv) {
  return no_gui(argc, argv);
}
#endif

const Command kCommands[] = {
    {"gui", "gui [FILE]", "open the desktop application (the default without a command)", cmd_gui,
     true, false},
    {"run", "run CASE [OPTIONS]", "run a case file headless (results, --snapshot FILE.png)",
     cmd_run, false, true},
    {"render", "render CASE_OR_PROJECT -o FILE.png [OPTIONS]",
     "render a snapshot or a plot offscreen", cmd_render, true, true},
    {"export", "export PROJECT [OPTIONS]", "write probes and lines as CSV, frames as VTU series",
     cmd_export, false, true},
    {"study", "study CASE --vary PATH=V1,V2,... -o DIR", "error against run time over settings",
     cmd_study, false, true},
    {"new", "new --surface FILE -o CASE.json", "a first case on a surface mesh or CAD file",
     cmd_new, false, true},
    {"schema", "schema --markdown | --json-schema",
     "the case-format reference generated from the schema", cmd_schema, false, true},
};

const Command* find_command(const char* name) {
  for (const Command& c : kCommands) {
    if (std::strcmp(c.name, name) == 0) return &c;
  }
  return nullptr;
}

void print_version() {
  std::printf("ShellSPH %s\n", shellsph::version());
  const char* wait = std::getenv("OMP_WAIT_POLICY");
  std::printf("OpenMP: up to %d threads (OMP_NUM_THREADS), waiting %s (OMP_WAIT_POLICY)\n",
              omp_get_max_threads(), wait ? wait : "default");
#if SHELLSPH_HAS_GUI
  // The versions come from the module (loaded here, as by `gui` and `render`).
  std::string why;
  if (const UiModuleApi* ui = ui_module(&why))
    std::printf("GUI and rendering: Qt %s, VTK %s\n", ui->qt_version(), ui->vtk_version());
  else
    std::printf("GUI and rendering: unavailable (%s)\n", why.c_str());
#else
  std::printf("headless build: no GUI or rendering (SHELLSPH_GUI=OFF)\n");
#endif
}

void print_help(std::FILE* out) {
  std::fprintf(out,
               "ShellSPH %s: meshfree (SPH) analysis of elastic shells\n\n"
               "Usage:\n"
               "  shellsph [gui] [FILE]         open the desktop application\n"
               "  shellsph COMMAND [ARGS...]    run a command headless (no display needed)\n"
               "  shellsph help COMMAND         options of one command\n"
               "  shellsph --help | --version\n\nCommands:\n",
               shellsph::version());
  for (const Command& c : kCommands) {
    std::fprintf(out, "  %-9s %s\n            %s\n", c.name, c.summary, c.usage);
  }
  std::fprintf(out,
               "\nExit status: 0 success, 1 the run failed, 2 bad command line or input,\n"
               "3 command not available in this build or not implemented yet.\n");
}

// Headless commands never talk to a display server, even when one is set.
void make_headless() {
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
}

int dispatch(const Command& c, int argc, char** argv) {
  if (c.headless) make_headless();
  return c.fn(argc, argv);
}

bool is_regular_file(const char* path) {
  struct stat st {};
  return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

int help_for(const char* name) {
  const Command* c = find_command(name);
  if (c == nullptr) {
    std::fprintf(stderr, "shellsph help: unknown command '%s' (see shellsph --help)\n", name);
    return kExitUsage;
  }
  char help_flag[] = "--help";
  char* args[] = {const_cast<char*>(c->name), help_flag, nullptr};
  return dispatch(*c, 2, args);
}

int run_main(int argc, char** argv) {
  static char gui_name[] = "gui";
  if (argc < 2) {
    char* args[] = {gui_name, nullptr};
    return cmd_gui(1, args);
  }
  const std::string first = argv[1];
  if (first == "--help" || first == "-h") {
    print_help(stdout);
    return kExitOk;
  }
  if (first == "--version" || first == "-V") {
    print_version();
    return kExitOk;
  }
  if (first == "help") {
    if (argc < 3) {
      print_help(stdout);
      return kExitOk;
    }
    return help_for(argv[2]);
  }
  if (const Command* c = find_command(argv[1])) return dispatch(*c, argc - 1, argv + 1);
  if (first[0] != '-' && is_regular_file(argv[1])) {
    argv[0] = gui_name;  // `shellsph FILE` == `shellsph gui FILE`
    return cmd_gui(argc, argv);
  }
  std::fprintf(stderr, "shellsph: unknown %s '%s' (see shellsph --help)\n",
               first[0] == '-' ? "option" : "command or missing file", argv[1]);
  return kExitUsage;
}

}  // namespace
}  // namespace shellsph::app

// OpenMP threads wait passively (they sleep at a barrier instead of spinning) unless the user
// chose a policy: on a machine shared with other processes spinning threads take the cores the
// others need and a two-thread run became four times slower than one thread (issue 15). The
// OpenMP runtime reads OMP_WAIT_POLICY once, when it is loaded (before main), so the process
// runs itself again with the variable set; if that fails it goes on with the default policy.
// A process that runs one thread (OMP_NUM_THREADS=1, or unset on a single processor) has no thread
// that could wait, and skips that second start (about half the CPU of starting the program).
// Memory in huge pages: the solver's large arrays (the factor, the stiffness, the kernel tables)
// are touched once each page when they are first written, and on a virtual machine a page fault
// is dear (pinched cylinder, 1,066 particles: 22,000 page faults, a quarter of the run's CPU).
// The main heap is reserved in one block of kHeapReserve, marked for transparent huge pages
// (honoured where the system's policy is "madvise" or "always"), and kept: allocations below
// kLargeBlock come from it (instead of a fresh mapping each), nothing is given back before exit.
// Memory is only reserved, not used, until it is written. Not done where reserving could fail
// an allocation: strict overcommit accounting (vm.overcommit_memory = 2), or less than four
// times the reservation of physical memory.
namespace {
bool strict_overcommit() {
  std::FILE* f = std::fopen("/proc/sys/vm/overcommit_memory", "r");
  if (!f) return true;  // unknown: assume the worst
  const int c = std::fgetc(f);
  std::fclose(f);
  return c != '0' && c != '1';
}

// Kept to the end of the process (use_huge_pages); volatile: a block whose address nothing reads
// would otherwise be optimised away with its malloc.
void* volatile heap_spacer = nullptr;

void use_huge_pages() {
  constexpr std::size_t kHeapReserve = std::size_t(1) << 30, kLargeBlock = std::size_t(256) << 20;
  const long pages = sysconf(_SC_PHYS_PAGES), page_size = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page_size <= 0 ||
      static_cast<double>(pages) * static_cast<double>(page_size) < 4.0 * kHeapReserve ||
      strict_overcommit())
    return;
  if (mallopt(M_MMAP_THRESHOLD, static_cast<int>(kLargeBlock)) == 0 ||
      mallopt(M_TRIM_THRESHOLD, static_cast<int>(kHeapReserve)) == 0 ||
      mallopt(M_TOP_PAD, static_cast<int>(kHeapReserve)) == 0)
    return;
  // One allocation larger than the heap's free top makes it grow by the pad. It is made just
  // larger than that top (mallinfo2's keepcost), so that the only page it touches beyond the
  // old break is the new top's header just past it; the heap from the first huge-page boundary
  // after that page to the new break is marked. (Marking must come before any write: a 2 MB
  // range with one 4 kB page already in it is never given a huge page.)
  char* const before = static_cast<char*>(sbrk(0));
  const std::size_t keep = mallinfo2().keepcost;
  void* volatile probe = std::malloc(keep + (std::size_t(64) << 10));
  char* const after = static_cast<char*>(sbrk(0));
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  const bool grew =
      probe && before != reinterpret_cast<char*>(-1) && after > before + (kHeapReserve >> 1);
  const auto probe_end = reinterpret_cast<std::uintptr_t>(static_cast<void*>(probe)) + keep +
                         (std::uintptr_t(64) << 10);
  const std::uintptr_t first = (probe_end + 4096 + kHuge - 1) & ~(kHuge - 1);
  if (grew) {
    const auto end = reinterpret_cast<std::uintptr_t>(after);
    if (end > first) madvise(reinterpret_cast<void*>(first), end - first, MADV_HUGEPAGE);
  }
  std::free(probe);
  // The heap's free top now starts where the probe did, below the first boundary: allocations
  // there would be faulted in 4 kB at a time (the Scordelis-Lo roof at spacing 0.6: a whole 2 MB
  // range of them, 512 page faults at about 12 us each here). A block that is never used
  // (address space only: its pages stay untouched) fills the gap, so that the heap's top starts
  // on the boundary.
  if (grew) {
    const auto top = reinterpret_cast<std::uintptr_t>(static_cast<void*>(probe));
    constexpr std::uintptr_t kHeader = 2 * sizeof(std::size_t);  // glibc's chunk header
    if (first > top + 2 * kHeader) heap_spacer = std::malloc(first - top - 2 * kHeader);
  }
  if (!grew) {  // no reservation (an address-space limit, say): glibc's defaults again
    mallopt(M_TOP_PAD, 128 * 1024);
    mallopt(M_TRIM_THRESHOLD, 128 * 1024);
  }
}
}  // namespace

int main(int argc, char** argv) {
  const char* threads = std::getenv("OMP_NUM_THREADS");
  const bool one_thread = threads ? threads[0] == '1' && (threads[1] == '\0' || threads[1] == ',')
                                  : sysconf(_SC_NPROCESSORS_ONLN) == 1;
  if (!one_thread && !std::getenv("OMP_WAIT_POLICY") &&
      setenv("OMP_WAIT_POLICY", "passive", 1) == 0)
    execv("/proc/self/exe", argv);
  use_huge_pages();  // after the second start: the heap of a first start that execs is lost
  return shellsph::app::run_main(argc, argv);
}
