// A checkpoint: the state needed to continue a run exactly, as named flat arrays of doubles and
// of 64-bit integers (the kernel, the statistics, the app's own progress each add theirs under a
// prefix). Values are kept bit for bit; io/checkpoint_file.h stores them in the data file.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace sim {

class Checkpoint {
 public:
  void put(const std::string& key, std::span<const double> values);
  void put(const std::string& key, std::span<const int64_t> values);
  // Taken over, not copied (the statistics' histories run to hundreds of megabytes).
  void put(const std::string& key, std::vector<double>&& values) { reals_[key] = std::move(values); }
  void put(const std::string& key, std::vector<int64_t>&& values) { ints_[key] = std::move(values); }
  void put(const std::string& key, double value) { put(key, std::span<const double>(&value, 1)); }
  void put_int(const std::string& key, int64_t value) {
    put(key, std::span<const int64_t>(&value, 1));
  }

  // Each throws std::runtime_error naming the key when it is missing or of another length.
  const std::vector<double>& reals(const std::string& key, size_t size) const;
  const std::vector<int64_t>& ints(const std::string& key, size_t size) const;
  const std::vector<double>& reals(const std::string& key) const;  // any length
  const std::vector<int64_t>& ints(const std::string& key) const;
  double real(const std::string& key) const { return reals(key, 1)[0]; }
  int64_t integer(const std::string& key) const { return ints(key, 1)[0]; }
  bool has(const std::string& key) const { return reals_.count(key) || ints_.count(key); }

  // Every array, by key: what a store writes.
  const std::map<std::string, std::vector<double>>& real_arrays() const { return reals_; }
  const std::map<std::string, std::vector<int64_t>>& int_arrays() const { return ints_; }

  bool operator==(const Checkpoint&) const = default;

 private:
  std::map<std::string, std::vector<double>> reals_;
  std::map<std::string, std::vector<int64_t>> ints_;
};

}  // namespace sim
