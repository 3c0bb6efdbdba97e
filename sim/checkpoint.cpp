#include "sim/checkpoint.h"

#include <stdexcept>


namespace sim {
namespace {

template <class T>
const std::vector<T>& lookup(const std::map<std::string, std::vector<T>>& m, const std::string& key,
                             long size) {
  auto it = m.find(key);
  if (it == m.end()) throw std::runtime_error("checkpoint: missing " + key);
  if (size >= 0 && it->second.size() != static_cast<size_t>(size))
    throw std::runtime_error("checkpoint: " + key + " has " + std::to_string(it->second.size()) +
                             " values, expected " + std::to_string(size));
  return it->second;
}

}  // namespace

void Checkpoint::put(const std::string& key, std::span<const double> values) {
  reals_[key].assign(values.begin(), values.end());
}

void Checkpoint::put(const std::string& key, std::span<const int64_t> values) {
  ints_[key].assign(values.begin(), values.end());
}

const std::vector<double>& Checkpoint::reals(const std::string& key, size_t size) const {
  return lookup(reals_, key, static_cast<long>(size));
}
const std::vector<int64_t>& Checkpoint::ints(const std::string& key, size_t size) const {
  return lookup(ints_, key, static_cast<long>(size));
}
const std::vector<double>& Checkpoint::reals(const std::string& key) const {
  return lookup(reals_, key, -1);
}
const std::vector<int64_t>& Checkpoint::ints(const std::string& key) const {
  return lookup(ints_, key, -1);
}

}  // namespace sim
