// Host side of the controller plugin ABI (controllers/include/usvsim/controller_abi.h).
//
// A controller NAME lives in the shared library `usvsim_controller_NAME.so`. load() looks
// for it, in this order:
//   1. NAME itself, when it contains a '/': an explicit path to the library;
//   2. next to the executable: `<dir of /proc/self/exe>/../lib/`, then `.../lib/usvsim/`
//      (the build tree's bin/ -> lib/, and a relocated install);
//   3. each directory of the environment variable USVSIM_PLUGIN_PATH (colon-separated);
//   4. the install prefix's plugin directory (USVSIM_INSTALL_PLUGIN_DIR, e.g.
//      /usr/local/lib/usvsim).
// The first match wins. The library is opened with dlopen(RTLD_NOW | RTLD_LOCAL); its
// entry point USVSIM_CONTROLLER_ENTRY returns the descriptor, which is refused when its
// ABI major version differs from the host's or when it is shorter than the host's
// descriptor. Every problem is a PluginError whose message names the library.
#pragma once

#include <csignal>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "usvsim/controller.hpp"
#include "usvsim/controller_abi.h"

namespace usvsim::hydro {
struct VesselParams;
struct FluidProperties;
}  // namespace usvsim::hydro

namespace usvsim {

class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Crash attribution for a supervising process (usvsim/isolation.hpp). While the host is inside
// a call into a plugin (dlopen, create, reset, step, destroy), the marker installed here holds
// the plugin's name and the call, and `active` is 1; the host clears it after the call. The
// marker lives in memory shared with the parent, so it survives the child's death. Null (the
// default): nothing is recorded. guard_lo/guard_hi: the inaccessible page after the plugin's
// error buffer, so that a fault there reads "wrote past err_len".
struct PluginCallMarker {
  volatile sig_atomic_t active;
  char plugin[64];
  char call[16];
  volatile uintptr_t guard_lo, guard_hi;
};
void set_plugin_call_marker(PluginCallMarker* marker);

// The error buffer passed to the plugin (err, err_len): host-owned, kErrorBufferSize bytes
// followed by a canary checked after every call and then an inaccessible guard page, so a
// plugin that writes past err_len is reported (small overrun) or faults (large overrun)
// instead of corrupting the host's heap.
inline constexpr size_t kPluginErrorBufferSize = 1024;

// ABI 1.2: fills `m` with the vessel's 3-DOF manoeuvring model (the one `usvsim verify` runs,
// hydro/maneuvering3dof.hpp) for the fluid. Returns false, with `m` zeroed, when the asset has
// no usable reference model or more cross-flow strips than USVSIM_MAX_CF_STRIPS; the host then
// leaves USVSIM_IN_MODEL unset. Allocates (call it at setup, not per step).
bool fill_maneuvering_model(const hydro::VesselParams& v, const hydro::FluidProperties& fluid,
                            usvsim_maneuvering_model& m);

// "MAJOR.MINOR" of a packed ABI version.
std::string abi_version_string(uint32_t version);

// The directories of steps 2-4 above, in search order (existing or not).
std::vector<std::filesystem::path> plugin_search_path();

// The file name of plugin NAME: "usvsim_controller_NAME.so".
std::string plugin_file_name(const std::string& name);

// Resolves NAME (or a path) to a library file; throws PluginError listing the searched
// directories when none exists.
std::filesystem::path find_plugin(const std::string& name_or_path);

struct PluginInfo {
  std::filesystem::path path;
  std::string name;          // descriptor name ("" when the library could not be read)
  std::string description;   // descriptor description
  uint32_t abi_version = 0;  // as declared by the plugin
  bool compatible = false;   // loadable by this host
  bool shadowed = false;     // an earlier directory has a plugin with the same file name
  std::string error;         // why it is not compatible
};

// Every `usvsim_controller_*.so` in the search path (steps 2-4), in search order and by
// file name within a directory. Each is opened to read its descriptor in a child process (a
// fork, so call it while the process has one thread): a library that crashes, exits or hangs
// in dlopen() (its constructors) is listed with the reason; nothing is created.
std::vector<PluginInfo> list_plugins();

// The same probe for one library file (a fork: call it while the process has one thread).
// info.error says why it cannot be loaded, e.g. "... SIGSEGV in dlopen".
PluginInfo probe_plugin(const std::filesystem::path& library);

// ABI 1.4: one configuration key a plugin reports (usvsim_config_key), copied out of the
// library.
struct PluginConfigKey {
  std::string key;  // "channel.key" or "key", as in the scenario's controller.config
  double default_value = 0.0;
  uint32_t kind = USVSIM_KEY_NUMBER;  // USVSIM_KEY_*
  std::string unit;
  std::string doc;
};
using PluginConfigKeys = std::vector<PluginConfigKey>;

// The table of descriptor d's config_keys (ABI 1.4), copied and checked (every key named,
// unique, with a finite default, a flag's 0 or 1, a known kind), in the plugin's order. nullopt
// when the plugin has none: a descriptor older than 1.4 (shorter than
// USVSIM_DESCRIPTOR_SIZE_1_3 + the pointer) or a NULL config_keys. A malformed table is a
// PluginError naming `library`.
std::optional<PluginConfigKeys> read_config_keys(const usvsim_controller_descriptor& d,
                                                 const std::string& library);

// Opens plugin NAME (or a path, see find_plugin) without creating a controller and returns
// read_config_keys() of its descriptor. The library is probed in a child process first
// (probe_plugin), so that one that crashes, exits or hangs in dlopen() is a PluginError with
// the reason, not the end of the caller. Throws PluginError (not found, not loadable, ABI
// mismatch, a malformed table).
std::optional<PluginConfigKeys> plugin_config_keys(const std::string& name_or_path);

// One loaded plugin with one controller instance. Owns the library handle and the
// instance: destruction calls destroy() and then dlclose().
class ControllerPlugin final : public Controller {
 public:
  // Loads NAME (or a path, see above) and creates an instance from `config_yaml` (the
  // scenario's controller.config map as YAML text; "{}" when empty). Throws PluginError.
  static std::unique_ptr<ControllerPlugin> load(const std::string& name_or_path,
                                                const std::string& config_yaml);
  ~ControllerPlugin() override;
  ControllerPlugin(const ControllerPlugin&) = delete;
  ControllerPlugin& operator=(const ControllerPlugin&) = delete;

  // Clears the controller's state; seed is the scenario's controller stream.
  void reset(uint64_t seed) override;
  // One controller tick. Sets the struct_size fields, calls the plugin and checks its
  // return code and that every output it declares (fx, fy, mz with USVSIM_OUT_FORCES,
  // thrust[0..n_thrusters) with USVSIM_OUT_THRUSTERS) is finite; any failure is a
  // PluginError naming the plugin, the field and the time. Does not allocate.
  void step(const usvsim_controller_input& in, usvsim_controller_output& out) override;

  [[nodiscard]] const std::string& name() const override { return name_; }
  // Checkpoints through the plugin's copy_state (ABI 1.3): the saved state is a second instance
  // created from the same configuration, holding a copy (it keeps the library loaded). Null when
  // the plugin has no copy_state; load_state() then throws PluginError naming the plugin.
  [[nodiscard]] std::shared_ptr<const ControllerState> save_state() const override;
  void load_state(const ControllerState& state) override;
  [[nodiscard]] bool can_copy_state() const;
  // read_config_keys() of this plugin's descriptor.
  [[nodiscard]] std::optional<PluginConfigKeys> config_keys() const;
  [[nodiscard]] const std::string& description() const { return description_; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] uint32_t abi_version() const { return descriptor_->abi_version; }

 private:
  ControllerPlugin() = default;
  [[noreturn]] void fail_step(const char* what, double t, uint32_t step_index) const;
  // f() (a call into the plugin named `call`) with the error buffer cleared before, the guard
  // page armed during and checked after, and the buffer terminated; returns what f returns.
  template <class F>
  auto guarded_call(const char* call, F&& f) const;
  // The same for a call returning a status: throws PluginError unless USVSIM_OK.
  template <class F>
  void checked_call(const char* call, F&& f) const;
  // descriptor_->copy_state(dst, src) with the error buffer and its guard; throws PluginError.
  void call_copy_state(void* dst, const void* src) const;
  // Throws PluginError when the plugin wrote into the canary after its error buffer.
  void check_error_guard(const char* call) const;
  [[nodiscard]] const void* guard_page() const;
  [[nodiscard]] size_t guard_size() const;

  void* handle_ = nullptr;
  const usvsim_controller_descriptor* descriptor_ = nullptr;
  void* instance_ = nullptr;
  std::filesystem::path path_;
  std::string name_;
  std::string description_;
  std::string config_yaml_;  // what create() was given, for save_state()'s second instance
  usvsim_controller_input in_{};
  char* err_ = nullptr;         // kPluginErrorBufferSize bytes inside err_region_
  void* err_region_ = nullptr;  // mmap: buffer + canary, then a PROT_NONE guard page
  size_t err_region_size_ = 0;
};

}  // namespace usvsim
