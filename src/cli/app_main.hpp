// Parsing and the one error style shared by the `mot3d` executable and its visual plugin.
#pragma once

#include "mot3d/strings.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <new>

namespace mot3d::cli {

inline const char* kAppDescription =
    "mot3d: online 3D multi-object tracking (Dao & Fremont two-stage association), KITTI and nuScenes "
    "evaluation, headless rendering and a synthetic LiDAR demo";

/// Parses and runs; a parse error prints CLI11's message, any other error
/// "mot3d: error: <what>" and exit status 1. Every message is bounded (bounded_message): the
/// readers quote bad values cut short already, this is the guard for anything else.
inline int run_app(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ValidationError& e) {  // a value refused by its check, e.g. a path of the wrong kind
    std::cerr << "mot3d: error: " << bounded_message(e.what()) << "\n";
    return 1;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << bounded_message(e.what()) << "\nRun with --help for more information.\n";
    return e.get_exit_code();
  } catch (const std::bad_alloc&) {
    std::cerr << "mot3d: error: out of memory (an input declares more data than this machine can hold)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "mot3d: error: " << bounded_message(e.what()) << "\n";
    return 1;
  }
  return 0;
}

}  // namespace mot3d::cli
