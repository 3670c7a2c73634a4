// Private to the plugin host (plugin_host.cpp, plugin_probe.cpp): the library file naming, an
// open library and the checked dlopen that both the loader and the listing's probe use.
#pragma once

#include "usvsim/plugin_host.hpp"

#include <dlfcn.h>

#include <filesystem>

namespace usvsim::plugin_detail {

inline constexpr const char* kPrefix = "usvsim_controller_";
inline constexpr const char* kSuffix = ".so";

// An open library with a validated descriptor; closes the handle unless released.
struct Library {
  void* handle = nullptr;
  const usvsim_controller_descriptor* desc = nullptr;
  Library() = default;
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
  ~Library() {
    if (handle != nullptr) dlclose(handle);
  }
  void* release() {
    void* h = handle;
    handle = nullptr;
    return h;
  }
};

// Opens `path` and checks the descriptor against this host's ABI. Throws PluginError.
void open_library(const std::filesystem::path& path, Library& lib);

}  // namespace usvsim::plugin_detail
