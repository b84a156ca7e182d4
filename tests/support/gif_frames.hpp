#pragma once
// Reads the structure of a GIF file (the GIF89a block layout) to count its frames, so that tests
// can check an animation without an image library.
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace vgas_test {

struct GifInfo {
  bool valid = false;  // the header, every block and the trailer were found
  int width = 0, height = 0, frames = 0;
  bool loops = false;  // the NETSCAPE2.0 application extension (an animation that repeats)
};

inline GifInfo read_gif_info(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  GifInfo info;
  if (b.size() < 13 || std::string(b.begin(), b.begin() + 6) != "GIF89a") return info;
  info.width = b[6] | (b[7] << 8), info.height = b[8] | (b[9] << 8);
  std::size_t at = 13;
  if (b[10] & 0x80) at += 3u << ((b[10] & 7) + 1);  // the global colour table
  auto skip_sub_blocks = [&] {
    while (at < b.size() && b[at] != 0) at += 1u + b[at];
    ++at;
  };
  while (at < b.size()) {
    const unsigned char kind = b[at++];
    if (kind == 0x3B) {
      info.valid = at == b.size();
      return info;
    }
    if (kind == 0x21 && at < b.size()) {  // an extension: its label, then sub-blocks
      const unsigned char label = b[at++];
      if (label == 0xFF && at + 12 <= b.size() && std::string(b.begin() + at + 1, b.begin() + at + 12) == "NETSCAPE2.0")
        info.loops = true;
      skip_sub_blocks();
    } else if (kind == 0x2C && at + 9 <= b.size()) {  // an image: descriptor, colour table, LZW data
      const unsigned char packed = b[at + 8];
      at += 9;
      if (packed & 0x80) at += 3u << ((packed & 7) + 1);
      ++at;  // the LZW minimum code size
      skip_sub_blocks();
      ++info.frames;
    } else {
      return info;
    }
  }
  return info;
}

}  // namespace vgas_test
