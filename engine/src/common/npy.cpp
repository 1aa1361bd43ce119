#include "c2g/common/npy.hpp"

#include <fstream>
#include <sstream>

#include "c2g/common/status.hpp"

namespace c2g {

namespace {

void write_npy(const std::string& path, const char* descr, const void* data, std::size_t bytes,
               const std::vector<int>& shape) {
  std::ostringstream dict;
  dict << "{'descr': '" << descr << "', 'fortran_order': False, 'shape': (";
  for (std::size_t i = 0; i < shape.size(); ++i)
    dict << shape[i] << (shape.size() == 1 || i + 1 < shape.size() ? "," : "");
  dict << "), }";
  std::string header = dict.str();
  // Magic (6) + version (2) + header length (2) + header, padded with spaces to a multiple of 64, ending in \n.
  const std::size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header.push_back('\n');
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError("cannot write " + path);
  out.write("\x93NUMPY\x01\x00", 8);
  const uint16_t len = static_cast<uint16_t>(header.size());
  out.put(static_cast<char>(len & 0xff));
  out.put(static_cast<char>(len >> 8));
  out << header;
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
  if (!out) throw InputError("failed writing " + path);
}

}  // namespace

void write_npy_u8(const std::string& path, const std::vector<uint8_t>& data, const std::vector<int>& shape) {
  write_npy(path, "|u1", data.data(), data.size(), shape);
}

void write_npy_f32(const std::string& path, const std::vector<float>& data, const std::vector<int>& shape) {
  write_npy(path, "<f4", data.data(), data.size() * sizeof(float), shape);
}

std::vector<uint8_t> read_npy_u8(const std::string& path, std::vector<int>* shape) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open " + path);
  char magic[10];
  in.read(magic, 10);
  if (!in || std::string(magic, 6) != "\x93NUMPY") throw InputError(path + ": not a .npy file");
  const std::size_t hlen =
      static_cast<uint8_t>(magic[8]) | (static_cast<std::size_t>(static_cast<uint8_t>(magic[9])) << 8);
  std::string header(hlen, '\0');
  in.read(header.data(), static_cast<std::streamsize>(hlen));
  if (header.find("'|u1'") == std::string::npos) throw InputError(path + ": dtype is not uint8");
  const auto open = header.find('('), close = header.find(')');
  if (open == std::string::npos || close == std::string::npos) throw InputError(path + ": no shape in header");
  shape->clear();
  std::stringstream dims(header.substr(open + 1, close - open - 1));
  std::string tok;
  std::size_t count = 1;
  while (std::getline(dims, tok, ',')) {
    if (tok.find_first_not_of(' ') == std::string::npos) continue;
    shape->push_back(std::stoi(tok));
    count *= static_cast<std::size_t>(shape->back());
  }
  std::vector<uint8_t> data(count);
  in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(count));
  if (!in) throw InputError(path + ": truncated data");
  return data;
}

}  // namespace c2g
