// A plugin's table of configuration keys and their defaults (ABI 1.4, the descriptor's
// config_keys). A plugin writes its keys once, as a constexpr std::array of usvsim_config_key,
// and reads its configuration through a KeyTable over that array, which takes every default
// from it: the table the host and tools/tune.py see and the defaults the plugin runs with are
// one definition.
//
//   inline constexpr std::array kKeys = {
//       usvsim::blocks::number_key("surge.kp", 200.0, "N/(m/s)", "proportional gain"),
//       usvsim::blocks::flag_key("surge.enabled", true, "false: Fx = 0")};
//   class Mine {
//    public:
//     static constexpr usvsim::blocks::KeyTable config_keys() { return KeyTable(kKeys); }
//     explicit Mine(std::string_view yaml) {
//       Config cfg = Config::parse(yaml);
//       kp_ = config_keys().number(cfg, "surge.kp", Bounds::positive());
//       cfg.finish();
//     }
//   };
// USVSIM_DEFINE_CONTROLLER exports the table of a class with a static config_keys().
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "config.hpp"
#include "usvsim/controller_abi.h"

namespace usvsim::blocks {

[[nodiscard]] constexpr usvsim_config_key number_key(const char* key, double value,
                                                     const char* unit, const char* doc) {
  return {key, value, USVSIM_KEY_NUMBER, 0u, unit, doc};
}
[[nodiscard]] constexpr usvsim_config_key flag_key(const char* key, bool value, const char* doc) {
  return {key, value ? 1.0 : 0.0, USVSIM_KEY_FLAG, 0u, "-", doc};
}

// a's keys, then b's.
template <size_t A, size_t B>
[[nodiscard]] constexpr std::array<usvsim_config_key, A + B> concat_keys(
    const std::array<usvsim_config_key, A>& a, const std::array<usvsim_config_key, B>& b) {
  std::array<usvsim_config_key, A + B> out{};
  for (size_t i = 0; i < A; ++i) out[i] = a[i];
  for (size_t i = 0; i < B; ++i) out[A + i] = b[i];
  return out;
}

// A view of a plugin's key array (static storage: it outlives every KeyTable).
class KeyTable {
 public:
  template <size_t N>
  constexpr explicit KeyTable(const std::array<usvsim_config_key, N>& keys)
      : keys_(keys.data()), n_(N) {}

  [[nodiscard]] constexpr size_t size() const { return n_; }
  [[nodiscard]] constexpr const usvsim_config_key& operator[](size_t i) const { return keys_[i]; }
  // Index of `key`, size() when it is not in the table. (An index, not a pointer compared
  // with nullptr: GCC with -fsanitize=address does not fold that comparison in a constant
  // expression, which the static_asserts on the tables need.)
  [[nodiscard]] constexpr size_t index_of(std::string_view key) const {
    for (size_t i = 0; i < n_; ++i) {
      if (std::string_view(keys_[i].key) == key) return i;
    }
    return n_;
  }
  [[nodiscard]] constexpr const usvsim_config_key* find(std::string_view key) const {
    const size_t i = index_of(key);
    return i < n_ ? &keys_[i] : nullptr;
  }
  // The default of `key`. A key missing from the table, or of the other kind, is a bug of the
  // plugin: std::logic_error (a compile error in a constant expression).
  [[nodiscard]] constexpr double default_of(std::string_view key, uint32_t kind) const {
    const size_t i = index_of(key);
    if (i == n_ || keys_[i].kind != kind) {
      throw std::logic_error("configuration key '" + std::string(key) +
                             "' is not in the plugin's key table as a " +
                             (kind == USVSIM_KEY_FLAG ? "flag" : "number"));
    }
    return keys_[i].default_value;
  }
  // cfg's value of number `key`, or the table's default.
  double number(Config& cfg, std::string_view key, const Bounds& bounds) const {
    return cfg.number(key, default_of(key, USVSIM_KEY_NUMBER), bounds);
  }
  // cfg's value of flag `key`, or the table's default.
  bool flag(Config& cfg, std::string_view key) const {
    return cfg.flag(key, default_of(key, USVSIM_KEY_FLAG) != 0.0);
  }
  // The ABI struct over the array (what the descriptor's config_keys returns).
  [[nodiscard]] constexpr usvsim_config_table table() const {
    return {static_cast<uint32_t>(sizeof(usvsim_config_table)),
            static_cast<uint32_t>(sizeof(usvsim_config_key)), static_cast<uint32_t>(n_), 0u, keys_};
  }

 private:
  const usvsim_config_key* keys_;
  size_t n_;
};

}  // namespace usvsim::blocks
