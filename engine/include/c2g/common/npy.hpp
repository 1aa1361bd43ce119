#pragma once
// NumPy .npy writer/reader (format 1.0, C order) for the C-map export and cost-to-go fields.
#include <cstdint>
#include <string>
#include <vector>

namespace c2g {

void write_npy_u8(const std::string& path, const std::vector<uint8_t>& data, const std::vector<int>& shape);
void write_npy_f32(const std::string& path, const std::vector<float>& data, const std::vector<int>& shape);
// Reads a uint8 array; throws InputError on a malformed file.
std::vector<uint8_t> read_npy_u8(const std::string& path, std::vector<int>* shape);

}  // namespace c2g
