#include "visual_commands.hpp"

#include <dlfcn.h>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace mot3d::cli {

bool wants_visual(int argc, char** argv) {
  if (argc < 2) return false;
  for (const auto& c : kVisualCommands)
    if (std::strcmp(argv[1], c.name) == 0) return true;
  if (std::strcmp(argv[1], "inspect") == 0)
    for (int i = 2; i < argc; ++i)
      if (std::strcmp(argv[i], "--frame") == 0 || std::strncmp(argv[i], "--frame=", 8) == 0) return true;
  return false;
}

int run_visual(int argc, char** argv) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path dir = ec ? fs::path(".") : exe.parent_path();
  const std::vector<fs::path> candidates = {dir / "libmot3d_visual.so", dir / ".." / "lib" / "mot3d" / "libmot3d_visual.so"};
  std::string errors;
  for (const auto& p : candidates) {
    if (!fs::exists(p, ec)) continue;
    void* lib = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
      errors += std::string("\n  ") + dlerror();
      continue;
    }
    using Main = int (*)(int, char**);
    auto entry = reinterpret_cast<Main>(dlsym(lib, "mot3d_visual_main"));
    if (!entry) {
      std::cerr << "mot3d: error: " << p.string() << ": no mot3d_visual_main entry point\n";
      return 1;
    }
    return entry(argc, argv);  // the plugin stays loaded until exit
  }
  std::cerr << "mot3d: error: `mot3d " << argv[1] << "` needs the renderer (libmot3d_visual.so next to the "
            << "executable), which this build does not have (configure with -DMOT3D_WITH_VIEWER=ON)" << errors << "\n";
  return 1;
}

}  // namespace mot3d::cli
