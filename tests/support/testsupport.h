#pragma once
// Paths to test data, from CMake definitions (never from the working directory).

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace kg::test {

inline std::string dataPath(const std::string& relative) {
    return std::string(KG_TEST_DATA_DIR) + "/" + relative;
}

inline bool sharedAvailable() {
    return std::filesystem::exists(std::string(KG_SHARED_DIR) + "/bvh/MANIFEST.md");
}

inline bool underCi() {
    const char* ci = std::getenv("CI");
    return ci && std::string(ci) == "true";
}

// The path of a file in the shared folder, or "" after saying the test is skipped
// (a failure under CI, where the shared files must be present).
inline std::string sharedPath(const std::string& relative) {
    if (sharedAvailable())
        return std::string(KG_SHARED_DIR) + "/" + relative;
    if (underCi())
        FAIL("the shared files are missing at " KG_SHARED_DIR " (CI=true)");
    WARN("skipped: the shared files are not at " KG_SHARED_DIR " (set KG_SHARED_DIR)");
    return {};
}

} // namespace kg::test

#include <atomic>
#include <unistd.h>

namespace kg::test {

// A fresh path in the system's temporary folder (the file is not created).
inline std::string tempPath(const std::string& suffix) {
    static std::atomic<int> counter{0};
    return (std::filesystem::temp_directory_path() /
            ("kgtest-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + suffix))
        .string();
}

} // namespace kg::test

#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace kg::test {

struct CliRun {
    int exitCode = -1;
    std::string out;
    std::string err;
};

inline std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Runs kinetograph-cli with the given (shell-quoted by the caller) arguments.
inline CliRun runCli(const std::string& arguments) {
    std::string out = tempPath(".out");
    std::string err = tempPath(".err");
    std::string command =
        std::string("'") + KG_CLI_PATH + "' " + arguments + " >'" + out + "' 2>'" + err + "'";
    int status = std::system(command.c_str());
    CliRun run;
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    run.out = slurp(out);
    run.err = slurp(err);
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return run;
}

} // namespace kg::test

namespace kg::test {

// A path in single quotes, for runCli's shell command line.
inline std::string quote(const std::string& path) {
    return "'" + path + "'";
}
// The bundled sample motion.
inline const std::string kSample =
    std::string(KG_SOURCE_DIR) + "/resources/sample/kinetograph_sample.bvh";

} // namespace kg::test
