// Controller plugin host: search, dlopen, ABI checks, and the checked step(). The listing's
// probe of each library in a child process is in plugin_probe.cpp.
#include "usvsim/plugin_host.hpp"

#include "plugin_host_internal.hpp"

#include "usvsim/hydro/maneuvering3dof.hpp"
#include "usvsim/outside_text.hpp"

#include <dlfcn.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace usvsim {

namespace fs = std::filesystem;
using namespace plugin_detail;  // kPrefix, kSuffix, Library, open_library (internal header)

namespace {

const char* status_name(int rc) {
  switch (rc) {
    case USVSIM_ERR_CONFIG:
      return "configuration error";
    case USVSIM_ERR_INPUT:
      return "input error";
    case USVSIM_ERR_INTERNAL:
      return "internal error";
    default:
      return "error";
  }
}

// The ABI header's USVSIM_ABI_MAJOR_OF/MINOR_OF use C casts (-Wold-style-cast in C++).
constexpr uint32_t abi_major(uint32_t v) { return v >> 16u; }
constexpr uint32_t abi_minor(uint32_t v) { return v & 0xffffu; }
static_assert(abi_major(USVSIM_CONTROLLER_ABI_VERSION) == USVSIM_CONTROLLER_ABI_MAJOR);
static_assert(abi_minor(USVSIM_CONTROLLER_ABI_VERSION) == USVSIM_CONTROLLER_ABI_MINOR);

// The plugin's error text as the host passes it on: one clean line (usvsim/outside_text.hpp),
// so that it cannot inject structure into report.md, records into CSV files or escape
// sequences into the terminal.
std::string plugin_message(const char* err) {
  return err[0] != '\0' ? clean_line(err) : "(no message)";
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

std::atomic<PluginCallMarker*> g_marker{nullptr};

// Canary after the error buffer: kCanarySize bytes of kCanaryByte, checked after each call.
constexpr size_t kCanarySize = 64;
constexpr unsigned char kCanaryByte = 0xA5;

// Records a call into a plugin in the supervisor's marker (see PluginCallMarker); no-op
// without one. Copies at most 64 bytes: no allocation (step() runs in the hot path).
class CallScope {
 public:
  CallScope(const char* plugin, const char* call, const void* guard = nullptr,
            size_t guard_size = 0)
      : m_(g_marker.load(std::memory_order_relaxed)) {
    if (m_ == nullptr) return;
    copy(m_->plugin, sizeof(m_->plugin), plugin);
    copy(m_->call, sizeof(m_->call), call);
    m_->guard_lo = reinterpret_cast<uintptr_t>(guard);
    m_->guard_hi = reinterpret_cast<uintptr_t>(guard) + guard_size;
    std::atomic_signal_fence(std::memory_order_seq_cst);
    m_->active = 1;
  }
  ~CallScope() {
    if (m_ != nullptr) m_->active = 0;
  }
  CallScope(const CallScope&) = delete;
  CallScope& operator=(const CallScope&) = delete;

 private:
  static void copy(char* dst, size_t n, const char* src) {
    size_t i = 0;
    for (; src != nullptr && src[i] != '\0' && i + 1 < n; ++i) dst[i] = src[i];
    dst[i] = '\0';
  }
  PluginCallMarker* m_;
};

}  // namespace

namespace plugin_detail {

// Opens `path` and checks the descriptor against this host's ABI. Throws PluginError.
void open_library(const fs::path& path, Library& lib) {
  dlerror();
  {
    CallScope scope(path.filename().c_str(), "dlopen");
    lib.handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  }
  if (lib.handle == nullptr) {
    const char* e = dlerror();
    throw PluginError("cannot load controller plugin library " + quoted(path) + ": " +
                      (e != nullptr ? e : "unknown dlopen error"));
  }
  dlerror();
  void* sym = dlsym(lib.handle, USVSIM_CONTROLLER_ENTRY);
  if (sym == nullptr) {
    throw PluginError(quoted(path) + " is not a usvsim controller plugin: it does not export " +
                      USVSIM_CONTROLLER_ENTRY);
  }
  usvsim_controller_get_fn get = nullptr;
  static_assert(sizeof(get) == sizeof(sym));
  std::memcpy(&get, &sym, sizeof(get));  // object pointer -> function pointer (POSIX dlsym)
  const usvsim_controller_descriptor* d = nullptr;
  {
    CallScope scope(path.filename().c_str(), "get");
    d = get(USVSIM_CONTROLLER_ABI_VERSION);
  }
  const std::string host = abi_version_string(USVSIM_CONTROLLER_ABI_VERSION);
  if (d == nullptr) {
    throw PluginError("controller plugin library " + quoted(path) + " refused host ABI " + host +
                      " (" + USVSIM_CONTROLLER_ENTRY + " returned NULL)");
  }
  const std::string plugin = abi_version_string(d->abi_version);
  if (abi_major(d->abi_version) != USVSIM_CONTROLLER_ABI_MAJOR) {
    throw PluginError("controller plugin library " + quoted(path) +
                      " was built for controller ABI " + plugin +
                      ", but this host implements ABI " + host +
                      " (major versions must match); rebuild the plugin against this usvsim's "
                      "controller_abi.h");
  }
  // ABI 1.3 and 1.4 appended the optional copy_state and config_keys: the 1.0-1.2 descriptor is
  // the shortest accepted.
  if (d->struct_size < USVSIM_DESCRIPTOR_SIZE_1_0) {
    throw PluginError("controller plugin library " + quoted(path) + " (ABI " + plugin +
                      ") declares a descriptor of " + std::to_string(d->struct_size) +
                      " bytes, shorter than the " + std::to_string(USVSIM_DESCRIPTOR_SIZE_1_0) +
                      " bytes of host ABI " + host +
                      "; rebuild the plugin against this usvsim's controller_abi.h");
  }
  if (d->create == nullptr || d->destroy == nullptr || d->reset == nullptr || d->step == nullptr) {
    throw PluginError("controller plugin library " + quoted(path) + " (ABI " + plugin +
                      ") has a descriptor without create/destroy/reset/step functions");
  }
  lib.desc = d;
}

}  // namespace plugin_detail

namespace {

bool valid_name(const std::string& name) {
  if (name.empty()) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}

}  // namespace

void set_plugin_call_marker(PluginCallMarker* marker) {
  g_marker.store(marker, std::memory_order_relaxed);
}

std::string abi_version_string(uint32_t version) {
  return std::to_string(abi_major(version)) + "." + std::to_string(abi_minor(version));
}

std::string plugin_file_name(const std::string& name) { return kPrefix + name + kSuffix; }

std::vector<fs::path> plugin_search_path() {
  std::vector<fs::path> dirs;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && !exe.empty()) {
    const fs::path lib = exe.parent_path().parent_path() / "lib";
    dirs.push_back(lib);
    dirs.push_back(lib / "usvsim");
  }
  if (const char* env = std::getenv("USVSIM_PLUGIN_PATH"); env != nullptr) {
    const std::string s(env);
    size_t start = 0;
    while (start <= s.size()) {
      size_t end = s.find(':', start);
      if (end == std::string::npos) end = s.size();
      if (end > start) dirs.emplace_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
#ifdef USVSIM_INSTALL_PLUGIN_DIR
  dirs.emplace_back(USVSIM_INSTALL_PLUGIN_DIR);
#endif
  return dirs;
}

fs::path find_plugin(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos) {
    const fs::path p(name_or_path);
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
      throw PluginError("controller plugin library " + quoted(p) + " does not exist");
    }
    return p;
  }
  if (!valid_name(name_or_path)) {
    throw PluginError("invalid controller plugin name '" + name_or_path +
                      "' (expected letters, digits, '_', '-' or '.', or a path with a '/')");
  }
  const std::string file = plugin_file_name(name_or_path);
  std::string searched;
  for (const fs::path& dir : plugin_search_path()) {
    std::error_code ec;
    const fs::path p = dir / file;
    if (fs::is_regular_file(p, ec)) return p;
    searched += (searched.empty() ? "" : ", ") + dir.string();
  }
  throw PluginError("controller plugin '" + name_or_path + "' not found: no " + file + " in " +
                    (searched.empty() ? std::string("(empty search path)") : searched) +
                    "; set USVSIM_PLUGIN_PATH to the directory that holds it, or give the "
                    "library's path");
}

std::unique_ptr<ControllerPlugin> ControllerPlugin::load(const std::string& name_or_path,
                                                         const std::string& config_yaml) {
  const fs::path path = find_plugin(name_or_path);
  Library lib;
  open_library(path, lib);
  std::unique_ptr<ControllerPlugin> plugin(new ControllerPlugin());
  plugin->path_ = path;
  plugin->descriptor_ = lib.desc;
  plugin->name_ = lib.desc->name != nullptr ? lib.desc->name : path.stem().string();
  plugin->description_ = lib.desc->description != nullptr ? lib.desc->description : "";
  plugin->config_yaml_ = config_yaml.empty() ? "{}" : config_yaml;
  // The error buffer: [.. buffer | canary][guard page], the buffer ending at the canary.
  const size_t page = static_cast<size_t>(sysconf(_SC_PAGESIZE));
  const size_t data = (kPluginErrorBufferSize + kCanarySize + page - 1) / page * page;
  void* region =
      mmap(nullptr, data + page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (region == MAP_FAILED) throw PluginError("cannot allocate the plugin error buffer");
  plugin->err_region_ = region;
  plugin->err_region_size_ = data + page;
  char* base = static_cast<char*>(region);
  if (mprotect(base + data, page, PROT_NONE) != 0) {
    throw PluginError("cannot protect the plugin error buffer's guard page");
  }
  plugin->err_ = base + data - kCanarySize - kPluginErrorBufferSize;
  std::memset(plugin->err_ + kPluginErrorBufferSize, kCanaryByte, kCanarySize);
  plugin->err_[0] = '\0';
  void* inst = nullptr;
  {
    CallScope scope(plugin->name_.c_str(), "create", base + data, page);
    inst = lib.desc->create(config_yaml.empty() ? "{}" : config_yaml.c_str(), plugin->err_,
                            kPluginErrorBufferSize);
  }
  plugin->instance_ = inst;
  plugin->handle_ = lib.release();
  plugin->check_error_guard("create");
  plugin->err_[kPluginErrorBufferSize - 1] = '\0';
  if (inst == nullptr) {
    throw PluginError("controller plugin '" + plugin->name_ + "' (" + path.string() +
                      ") failed to create its controller: " + plugin_message(plugin->err_));
  }
  return plugin;
}

ControllerPlugin::~ControllerPlugin() {
  if (instance_ != nullptr && descriptor_ != nullptr) {
    CallScope scope(name_.c_str(), "destroy");
    descriptor_->destroy(instance_);
  }
  if (handle_ != nullptr) dlclose(handle_);
  if (err_region_ != nullptr) munmap(err_region_, err_region_size_);
}

void ControllerPlugin::check_error_guard(const char* call) const {
  for (size_t i = 0; i < kCanarySize; ++i) {
    if (static_cast<unsigned char>(err_[kPluginErrorBufferSize + i]) != kCanaryByte) {
      throw PluginError("controller plugin '" + name_ + "' (" + path_.string() +
                        ") wrote past the end of its error buffer (err_len = " +
                        std::to_string(kPluginErrorBufferSize) + " bytes) in " + call);
    }
  }
}

const void* ControllerPlugin::guard_page() const {
  return err_ + kPluginErrorBufferSize + kCanarySize;
}

size_t ControllerPlugin::guard_size() const {
  return err_region_size_ - static_cast<size_t>(static_cast<const char*>(guard_page()) -
                                                static_cast<const char*>(err_region_));
}

template <class F>
auto ControllerPlugin::guarded_call(const char* call, F&& f) const {
  err_[0] = '\0';
  auto result = [&] {
    CallScope scope(name_.c_str(), call, guard_page(), guard_size());
    return f();
  }();
  check_error_guard(call);
  err_[kPluginErrorBufferSize - 1] = '\0';
  return result;
}

template <class F>
void ControllerPlugin::checked_call(const char* call, F&& f) const {
  const int rc = guarded_call(call, std::forward<F>(f));
  if (rc != USVSIM_OK) {
    throw PluginError("controller plugin '" + name_ + "' (" + path_.string() + ") " + call +
                      " failed (" + status_name(rc) + "): " + plugin_message(err_));
  }
}

void ControllerPlugin::reset(uint64_t seed) {
  checked_call("reset",
               [&] { return descriptor_->reset(instance_, seed, err_, kPluginErrorBufferSize); });
}

namespace {

// A plugin controller's saved state (ControllerPlugin::save_state): a second instance of the
// plugin holding a copy of the state; it holds a reference to the library, so the instance can
// be destroyed after the ControllerPlugin that made it.
class PluginState final : public ControllerState {
 public:
  PluginState(const usvsim_controller_descriptor* desc, void* instance, void* handle)
      : desc_(desc), instance_(instance), handle_(handle) {}
  ~PluginState() override {
    desc_->destroy(instance_);
    if (handle_ != nullptr) dlclose(handle_);
  }
  PluginState(const PluginState&) = delete;
  PluginState& operator=(const PluginState&) = delete;
  const usvsim_controller_descriptor* desc_;
  void* instance_;
  void* handle_;
};

}  // namespace

void ControllerPlugin::call_copy_state(void* dst, const void* src) const {
  checked_call("copy_state",
               [&] { return descriptor_->copy_state(dst, src, err_, kPluginErrorBufferSize); });
}

bool ControllerPlugin::can_copy_state() const {
  // ABI 1.3's descriptor ends with copy_state; a 1.4 one is longer.
  return descriptor_->struct_size >= USVSIM_DESCRIPTOR_SIZE_1_3 &&
         descriptor_->copy_state != nullptr;
}

std::shared_ptr<const ControllerState> ControllerPlugin::save_state() const {
  if (!can_copy_state()) return nullptr;
  void* copy = guarded_call("create", [&] {
    return descriptor_->create(config_yaml_.c_str(), err_, kPluginErrorBufferSize);
  });
  if (copy == nullptr) {
    throw PluginError("controller plugin '" + name_ + "' (" + path_.string() +
                      ") failed to create the instance of a saved state: " + plugin_message(err_));
  }
  // Our own reference to the library, for the saved instance's destroy().
  void* handle = dlopen(path_.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NOLOAD);
  auto state = std::make_shared<PluginState>(descriptor_, copy, handle);
  call_copy_state(copy, instance_);
  return state;
}

void ControllerPlugin::load_state(const ControllerState& state) {
  const auto* s = dynamic_cast<const PluginState*>(&state);
  if (!can_copy_state()) {
    throw PluginError("controller plugin '" + name_ + "' (" + path_.string() + ", ABI " +
                      abi_version_string(descriptor_->abi_version) +
                      ") cannot restore a saved state: checkpoints need the ABI 1.3 copy_state");
  }
  if (s == nullptr || s->desc_ != descriptor_) {
    throw PluginError("controller plugin '" + name_ + "' (" + path_.string() +
                      "): the saved state is not one of this plugin's");
  }
  call_copy_state(instance_, s->instance_);
}

void ControllerPlugin::fail_step(const char* what, double t, uint32_t step_index) const {
  char when[96];
  std::snprintf(when, sizeof(when), " at t = %.3f s (tick %u)", t, step_index);
  throw PluginError("controller plugin '" + name_ + "' (" + path_.string() + ") " + what + when);
}

void ControllerPlugin::step(const usvsim_controller_input& in, usvsim_controller_output& out) {
  in_ = in;
  in_.struct_size = static_cast<uint32_t>(sizeof(usvsim_controller_input));
  in_.vessel.struct_size = static_cast<uint32_t>(sizeof(usvsim_vessel_constants));
  out = usvsim_controller_output{};
  out.struct_size = static_cast<uint32_t>(sizeof(usvsim_controller_output));
  const int rc = guarded_call("step", [&] {
    return descriptor_->step(instance_, &in_, &out, err_, kPluginErrorBufferSize);
  });
  if (rc != USVSIM_OK) {
    const std::string msg =
        std::string("step failed (") + status_name(rc) + "): " + plugin_message(err_) + ",";
    fail_step(msg.c_str(), in.t, in.step_index);
  }
  if ((out.flags & (USVSIM_OUT_FORCES | USVSIM_OUT_THRUSTERS)) == 0u) {
    fail_step("returned no output (flags has neither USVSIM_OUT_FORCES nor USVSIM_OUT_THRUSTERS)",
              in.t, in.step_index);
  }
  auto check = [&](double v, const char* field) {
    if (!std::isfinite(v)) {
      char buf[96];
      std::snprintf(buf, sizeof(buf), "returned a non-finite %s (%g)", field, v);
      fail_step(buf, in.t, in.step_index);
    }
  };
  if ((out.flags & USVSIM_OUT_FORCES) != 0u) {
    check(out.fx, "fx");
    check(out.fy, "fy");
    check(out.mz, "mz");
  }
  if ((out.flags & USVSIM_OUT_THRUSTERS) != 0u) {
    if (out.n_thrusters > USVSIM_MAX_THRUSTERS) {
      fail_step("returned n_thrusters > USVSIM_MAX_THRUSTERS", in.t, in.step_index);
    }
    static constexpr const char* kThrustNames[USVSIM_MAX_THRUSTERS] = {
        "thrust[0]", "thrust[1]", "thrust[2]", "thrust[3]",
        "thrust[4]", "thrust[5]", "thrust[6]", "thrust[7]"};
    for (uint32_t i = 0; i < out.n_thrusters; ++i) check(out.thrust[i], kThrustNames[i]);
  }
  if (out.n_diagnostics > USVSIM_MAX_DIAGNOSTICS) {
    fail_step("returned n_diagnostics > USVSIM_MAX_DIAGNOSTICS", in.t, in.step_index);
  }
  for (uint32_t i = 0; i < out.n_diagnostics; ++i) {
    out.diag[i].name[USVSIM_DIAG_NAME_LEN - 1] = '\0';
    if (!std::isfinite(out.diag[i].value)) {
      char buf[USVSIM_DIAG_NAME_LEN + 64];
      std::snprintf(buf, sizeof(buf), "returned a non-finite diagnostic '%s' (%g)",
                    out.diag[i].name, out.diag[i].value);
      fail_step(buf, in.t, in.step_index);
    }
  }
}

bool fill_maneuvering_model(const hydro::VesselParams& v, const hydro::FluidProperties& fluid,
                            usvsim_maneuvering_model& m) {
  m = usvsim_maneuvering_model{};
  m.struct_size = static_cast<uint32_t>(sizeof(usvsim_maneuvering_model));
  const hydro::ManeuveringParams& p = v.maneuvering;
  if (!(p.m11 > 0.0) || !(p.m22 > 0.0) || !(p.m33 > 0.0)) return false;  // no reference model
  // The strips exactly as the 3-DOF model builds them (from the hull sections or a profile).
  std::unique_ptr<hydro::ManeuveringModel3Dof> ref;
  try {
    ref = std::make_unique<hydro::ManeuveringModel3Dof>(v, fluid);
  } catch (const std::invalid_argument&) {
    return false;
  }
  const auto lever = ref->cross_flow_levers();
  const auto k = ref->cross_flow_k();
  if (lever.size() > USVSIM_MAX_CF_STRIPS) return false;
  m.n_cf_strips = static_cast<uint32_t>(lever.size());
  for (size_t i = 0; i < lever.size(); ++i) {
    m.cf_lever[i] = lever[i];
    m.cf_k[i] = k[i];
  }
  m.m11 = p.m11;
  m.m22 = p.m22;
  m.m23 = p.m23;
  m.m33 = p.m33;
  m.X_u = p.X_u;
  m.X_uu = p.X_uu;
  m.Y_v = p.Y_v;
  m.Y_r = p.Y_r;
  m.Y_vv = p.Y_vv;
  m.Y_rv = p.Y_rv;
  m.Y_vr = p.Y_vr;
  m.Y_rr = p.Y_rr;
  m.Y_uv = p.Y_uv;
  m.Y_ur = p.Y_ur;
  m.N_v = p.N_v;
  m.N_r = p.N_r;
  m.N_vv = p.N_vv;
  m.N_rv = p.N_rv;
  m.N_vr = p.N_vr;
  m.N_rr = p.N_rr;
  m.N_uv = p.N_uv;
  m.N_ur = p.N_ur;
  m.munk_moment = p.munk_moment ? 1u : 0u;
  return true;
}

}  // namespace usvsim
