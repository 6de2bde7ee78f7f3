#include "lib/text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <system_error>

namespace sn {

Expected<std::string> ReadTextFile(const std::filesystem::path& path, std::uintmax_t max_bytes, std::string_view what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return InputError(path.string() + ": not a file (a folder), so no " + std::string(what));
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) return InputError(path.string() + ": cannot open the " + std::string(what) + ": " + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const std::size_t got = std::fread(buffer, 1, sizeof buffer, f.get());
    if (got > 0) {
      if (text.size() + got > max_bytes)
        return InputError(path.string() + ": the " + std::string(what) + " is larger than " +
                          std::to_string(max_bytes >> 20) + " MiB; refused");
      text.append(buffer, got);
    }
    if (got < sizeof buffer) {
      if (std::ferror(f.get()))
        return InputError(path.string() + ": cannot read the " + std::string(what) + ": " + std::strerror(errno));
      break;
    }
  }
  return text;
}

}  // namespace sn
