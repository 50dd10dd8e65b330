#include "io/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>

namespace railsim {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void throwCannotWrite(const std::string& path) {
  throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
}

std::mutex& getInputsMutex() {
  static std::mutex mutex;
  return mutex;
}

std::vector<fs::path>& getInputs() {
  static std::vector<fs::path> inputs;
  return inputs;
}

// The temporaries open now, for the signal handler: fixed storage, no allocation at signal time.
constexpr int kSlots = 256;
constexpr size_t kPathBytes = 4096;
char g_temporaries[kSlots][kPathBytes];
std::atomic<bool> g_used[kSlots];

int claimSlot(const std::string& temporary) {
  if (temporary.size() >= kPathBytes) return -1;
  for (int s = 0; s < kSlots; ++s) {
    bool expected = false;
    if (g_used[s].compare_exchange_strong(expected, true)) {
      std::memcpy(g_temporaries[s], temporary.c_str(), temporary.size() + 1);
      return s;
    }
  }
  return -1;  // more than kSlots at once: still removed on failure, not at a signal
}

extern "C" void removeTemporariesAndDie(int signal) {
  for (int s = 0; s < kSlots; ++s)
    if (g_used[s]) ::unlink(g_temporaries[s]);
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

}  // namespace

void protectInputs(const std::vector<std::string>& paths) {
  const std::lock_guard<std::mutex> lock(getInputsMutex());
  for (const std::string& p : paths) getInputs().emplace_back(p);
}

void checkOutputPath(const std::string& path) {
  const auto refuse = [&](const std::string& why) {
    throw OutputRefused(path + ": " + why + "; choose another file");
  };
  if (path.empty()) refuse("an empty file name");
  struct stat link {};
  if (::lstat(path.c_str(), &link) != 0) {  // a new file, in a directory that must take it
    const fs::path parent = fs::path(path).parent_path();
    const std::string directory = parent.empty() ? "." : parent.string();
    struct stat dir {};
    if (::stat(directory.c_str(), &dir) != 0 || !S_ISDIR(dir.st_mode))
      refuse("its directory " + directory + " does not exist");
    if (::access(directory.c_str(), W_OK) != 0)
      refuse("its directory " + directory + " is read-only");
    return;
  }
  if (S_ISLNK(link.st_mode)) refuse("is a symbolic link, which would be replaced by a file");
  if (S_ISDIR(link.st_mode)) refuse("is a directory");
  if (!S_ISREG(link.st_mode)) refuse("is not a regular file (a device, a pipe or a socket)");
  // Renaming over a file needs only the directory's permission: ask for the file's own. Root may
  // write anything, so a file without any write bit counts as read-only too.
  if ((link.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0 || ::access(path.c_str(), W_OK) != 0)
    refuse("is read-only");
  const std::lock_guard<std::mutex> lock(getInputsMutex());
  std::error_code error;
  for (const fs::path& input : getInputs())
    if (fs::equivalent(path, input, error)) refuse("is an input of this run");
}

void installTemporaryFileCleanup() {
  struct sigaction action {};
  action.sa_handler = removeTemporariesAndDie;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  checkOutputPath(path_);
  // Unique to the process and, through the counter, to the call: studies write on worker threads.
  static std::atomic<unsigned> count{0};
  temporary_ = path_ + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(count++);
  slot_ = claimSlot(temporary_);
  fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    const int saved = errno;
    if (slot_ >= 0) g_used[slot_] = false;
    errno = saved;
    throwCannotWrite(path_);
  }
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(temporary_.c_str());
  if (slot_ >= 0) g_used[slot_] = false;
}

void AtomicFile::write(const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throwCannotWrite(path_);
    data += n;
    size -= static_cast<size_t>(n);
  }
}

void AtomicFile::commit() {
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throwCannotWrite(path_);
  checkOutputPath(path_);  // nothing put in its place meanwhile
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) throwCannotWrite(path_);
  committed_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& contents) {
  AtomicFile file(path);
  file.write(contents.data(), contents.size());
  file.commit();
}

}  // namespace railsim
