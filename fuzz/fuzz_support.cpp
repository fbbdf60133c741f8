#include "fuzz_support.hpp"

#include <unistd.h>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <system_error>

#include "rampart/compare/core/output.hpp"
#include "rampart/packing/packing_io.hpp"

namespace rampart::fuzz {
namespace {

namespace fs = std::filesystem;

// The scratch folder, removed when the process exits normally (a crash
// leaves it in the temporary folder, with the input that caused it).
struct Scratch {
  fs::path dir;
  Scratch() {
    dir = fs::temp_directory_path() /
          ("rampart-fuzz-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "cases");
    const fs::path cases = fs::path(RAMPART_SOURCE_DIR) / "cases";
    for (const fs::directory_entry& e : fs::directory_iterator(cases)) {
      const fs::path name = e.path().filename();
      if (name == "studies") continue;
      fs::create_symlink(e.path(), dir / name);
      fs::create_symlink(e.path(), dir / "cases" / name);
    }
    fs::create_directories(dir / "studies");
    fs::create_directories(dir / "cases" / "studies");
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

}  // namespace

void finding(std::string_view target, std::string_view what) {
  std::cerr << "rampart fuzz finding (" << target << "): " << what << std::endl;
  std::abort();
}

namespace {

// The finding rule; `names_input(message)`: the refusal's message names
// the input it refuses as a whole.
void check_refusal(std::string_view target,
                   const std::function<bool(std::string_view)>& names_input,
                   const std::function<void()>& body) {
  try {
    body();
  } catch (const compare::InputError& e) {
    if (e.key().empty() && !names_input(e.what()))
      finding(target, std::string("exit-2 error naming no field: ") + e.what());
  } catch (const packing::PackingFormatError& e) {
    if (e.why().field.empty())
      finding(target,
              std::string("packing refused naming no field: ") + e.what());
  } catch (const compare::Error& e) {
    finding(target, "exit " + std::to_string(static_cast<int>(e.exit_code())) +
                        " error on validation: " + e.what());
  } catch (const std::exception& e) {
    finding(target, std::string("uncaught exception: ") + e.what());
  } catch (...) {
    finding(target, "uncaught exception of no std::exception type");
  }
}

}  // namespace

void expect_refusal_or_success(std::string_view target,
                               std::string_view document,
                               const std::function<void()>& body) {
  check_refusal(
      target,
      [&](std::string_view message) {
        return !document.empty() &&
               message.find(document) != std::string_view::npos;
      },
      body);
}

void expect_refusal_or_success(std::string_view target,
                               const std::vector<std::string>& arguments,
                               const std::function<void()>& body) {
  check_refusal(
      target,
      [&](std::string_view message) {
        for (const std::string& a : arguments) {
          // An empty argument quoted ('') is named too: "cannot read case
          // file ''" says what was given; so is the value of --opt=value.
          if (message.find("'" + a + "'") != std::string::npos) return true;
          const std::size_t eq = a.find('=');
          if (a.rfind("--", 0) == 0 && eq != std::string::npos &&
              message.find("'" + a.substr(eq + 1) + "'") != std::string::npos)
            return true;
        }
        return false;
      },
      body);
}

const fs::path& scratch_dir() {
  static const Scratch scratch;
  return scratch.dir;
}

}  // namespace rampart::fuzz
