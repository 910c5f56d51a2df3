#include "retrieval/libraryindex.h"

#include "capture/motionfile.h"
#include "mapping/mappingsuggest.h"
#include "notate/notator.h"
#include "util/atomicfile.h"
#include "util/contenthash.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <mutex>
#include <queue>
#include <set>
#include <thread>

namespace fs = std::filesystem;

namespace kg::core {
namespace {

bool isMotionFile(const fs::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension == ".bvh" || extension == ".csv";
}

// The mapping (or the error of a broken mapping file) that applies to a file: the nearest
// kinetograph-mapping.json in its folder or a folder above it, up to the root it was found under.
using FolderMapping = std::optional<Result<JointMapping>>;

class FolderMappings {
public:
    explicit FolderMappings(std::vector<fs::path> roots) : m_roots(std::move(roots)) {}

    const FolderMapping& forFile(const fs::path& file) {
        fs::path folder = file.parent_path();
        while (true) {
            if (const FolderMapping& here = inFolder(folder); here)
                return here;
            const bool atRoot = std::any_of(m_roots.begin(), m_roots.end(),
                                            [&](const fs::path& root) { return root == folder; });
            if (atRoot || folder == folder.parent_path())
                return m_none;
            folder = folder.parent_path();
        }
    }

private:
    const FolderMapping& inFolder(const fs::path& folder) {
        auto [at, inserted] = m_cache.try_emplace(folder.string());
        if (inserted) {
            const fs::path file = folder / kFolderMappingName;
            std::error_code ec;
            if (fs::is_regular_file(file, ec))
                at->second = loadMappingFile(file.string());
        }
        return at->second;
    }

    std::vector<fs::path> m_roots;
    std::map<std::string, FolderMapping> m_cache;
    FolderMapping m_none;
};

std::string doubtsText(const MappingSuggestion& suggestion) {
    std::string text = "the suggested joint mapping is not sure";
    const std::vector<ColumnEvidence> doubts = suggestion.doubts();
    constexpr std::size_t kNamed = 3; // a rig with nothing human in it has every column in doubt
    for (std::size_t i = 0; i < std::min(doubts.size(), kNamed); ++i)
        text += (i ? "; " : ": ") + columnKeyText(doubts[i].column) + ": " + doubts[i].why;
    if (doubts.size() > kNamed)
        text += "; and " + std::to_string(doubts.size() - kNamed) + " more columns";
    if (!suggestion.unresolved.empty())
        text += (doubts.empty() ? ": " : "; ") + suggestion.unresolved;
    return text + " (put a " + kFolderMappingName + " in its folder)";
}

Result<Score> notateClip(const std::string& path, const std::string& bytes, Clip clip,
                         const JointMapping& mapping, const std::string& hash) {
    if (mapping.positionRule && *mapping.positionRule != clip.positionRule) {
        Result<Clip> again = readMotionText(bytes, path, {.positionRule = mapping.positionRule});
        if (!again)
            return again.error();
        clip = std::move(*again);
    }
    Result<Skeleton> skeleton = compileSkeleton(clip);
    if (!skeleton)
        return skeleton.error();
    const NotatorJob job{.clip = &clip,
                         .skeleton = &*skeleton,
                         .mapping = &mapping,
                         .settings = NotationSettings::defaultsFor(clip.frameTime),
                         .source = {.path = path, .hash = hash}};
    return job.run();
}

// The results of the workers, handed to the thread that writes the library.
class ResultQueue {
public:
    void push(NotatedFile file) {
        {
            std::lock_guard lock(m_mutex);
            m_files.push(std::move(file));
        }
        m_ready.notify_one();
    }
    NotatedFile pop() {
        std::unique_lock lock(m_mutex);
        m_ready.wait(lock, [this] { return !m_files.empty(); });
        NotatedFile file = std::move(m_files.front());
        m_files.pop();
        return file;
    }

private:
    std::mutex m_mutex;
    std::condition_variable m_ready;
    std::queue<NotatedFile> m_files;
};

// The stored files (notated or skipped) under one of `roots` that no longer exist.
Result<std::vector<std::string>> gonePaths(const LibraryDb& library,
                                           const std::vector<fs::path>& roots) {
    Result<std::vector<std::string>> known = library.knownPaths();
    if (!known)
        return known.error();
    std::vector<std::string> gone;
    for (const std::string& path : *known) {
        const bool under = roots.empty() || std::any_of(roots.begin(), roots.end(), [&](auto& r) {
                               const std::string root = r.string();
                               return path == root || path.rfind(root + "/", 0) == 0;
                           });
        std::error_code ec;
        if (under && !fs::exists(path, ec))
            gone.push_back(path);
    }
    return gone;
}

} // namespace

Result<std::vector<std::string>> findMotionFiles(const std::vector<std::string>& paths) {
    std::set<std::string> found;
    for (const std::string& given : paths) {
        std::error_code ec;
        const fs::path path = fs::absolute(given, ec).lexically_normal();
        if (fs::is_regular_file(path, ec)) {
            found.insert(path.string());
            continue;
        }
        if (!fs::is_directory(path, ec))
            return Error{ErrorCode::Io, "no such file or folder", given};
        for (fs::recursive_directory_iterator
                 it(path, fs::directory_options::skip_permission_denied, ec),
             end;
             it != end; it.increment(ec)) {
            if (ec)
                break;
            if (it->is_regular_file(ec) && isMotionFile(it->path()))
                found.insert(it->path().lexically_normal().string());
        }
    }
    return std::vector<std::string>(found.begin(), found.end());
}

NotatedFile notateForLibrary(const std::string& path, const std::string& bytes,
                             const std::string& hash,
                             const std::optional<JointMapping>& folderMapping) {
    NotatedFile file{path, hash, std::nullopt, {}, bytes.size()};
    Result<Clip> clip = readMotionText(bytes, path);
    if (!clip) {
        file.skippedBecause = clip.error().format();
        return file;
    }
    JointMapping mapping;
    if (folderMapping) {
        mapping = *folderMapping;
    } else {
        const MappingSuggestion suggestion = suggestMapping(*clip);
        if (!suggestion.sure) {
            file.skippedBecause = doubtsText(suggestion);
            return file;
        }
        mapping = suggestion.mapping;
    }
    Result<Score> score = notateClip(path, bytes, std::move(*clip), mapping, file.hash);
    if (!score)
        file.skippedBecause = score.error().format();
    else if (score->endTick() > std::numeric_limits<std::int32_t>::max())
        file.skippedBecause = "longer than the library holds (about 4.4 million beats)";
    else
        file.score = prepareScore(*score);
    return file;
}

namespace {

// What an add works through, found before any file is read: the files, the folders given (whose
// stored files that are gone are forgotten), each file's folder mapping and stored hash.
struct IndexPlan {
    std::vector<std::string> files;
    std::vector<fs::path> roots;
    std::vector<FolderMapping> mappings;
    std::vector<std::optional<std::string>> stored;
    std::uintmax_t bytes = 0;
};

Result<IndexPlan> planIndex(LibraryDb& library, const std::vector<std::string>& paths) {
    Result<std::vector<std::string>> files = findMotionFiles(paths);
    if (!files)
        return files.error();
    IndexPlan plan{.files = std::move(files).value()};
    for (const std::string& given : paths) {
        std::error_code ec;
        const fs::path root = fs::absolute(given, ec).lexically_normal();
        plan.roots.push_back(fs::is_directory(root, ec) ? root : root.parent_path());
    }
    FolderMappings folders(plan.roots);
    for (const std::string& path : plan.files) {
        plan.mappings.push_back(folders.forFile(path));
        Result<std::optional<std::string>> hash = library.storedHash(path);
        if (!hash)
            return hash.error();
        plan.stored.push_back(*hash);
        std::error_code ec;
        plan.bytes += fs::file_size(path, ec);
    }
    return plan;
}

// A worker's part: file `i` of the plan read, hashed and (unless unchanged) notated.
NotatedFile indexFile(const IndexPlan& plan, std::size_t i) {
    const std::string& path = plan.files[i];
    Result<std::string> bytes = readWholeFile(path);
    if (!bytes)
        return {path, "", std::nullopt, bytes.error().format(), 0};
    const std::string hash = contentHash(*bytes);
    if (plan.stored[i] && *plan.stored[i] == hash)
        return {path, hash, std::nullopt, {}, bytes->size()};
    const FolderMapping& folder = plan.mappings[i];
    if (folder && !*folder)
        return {path, hash, std::nullopt, "its folder's mapping: " + folder->error().format(),
                bytes->size()};
    return notateForLibrary(path, *bytes, hash,
                            folder ? std::optional<JointMapping>(**folder) : std::nullopt);
}

// The writer's part: one file's outcome stored (its own transaction) and counted.
Status storeIndexed(LibraryDb& library, const NotatedFile& file, IndexReport& report,
                    IndexProgress& progress) {
    progress.bytesDone += file.bytes;
    ++progress.filesDone;
    if (file.score) {
        ++report.notated;
        report.frames += file.score->frames;
        progress.framesDone += file.score->frames;
        return library.storeScore(file.path, file.hash, *file.score);
    }
    if (!file.skippedBecause.empty()) {
        report.skipped.push_back({file.path, file.hash, file.skippedBecause});
        return library.storeSkipped(file.path, file.hash, file.skippedBecause);
    }
    ++report.unchanged;
    return Done{};
}

Status forgetGone(LibraryDb& library, const std::vector<fs::path>& roots, IndexReport& report) {
    Result<std::vector<std::string>> gone = gonePaths(library, roots);
    if (!gone)
        return gone.error();
    for (const std::string& path : *gone) {
        if (Status forgotten = library.forget(path); !forgotten)
            return forgotten;
        ++report.forgotten;
    }
    return Done{};
}

double secondsSince(std::chrono::steady_clock::time_point started) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

} // namespace

Result<IndexReport> addToLibrary(LibraryDb& library, const IndexOptions& options) {
    const auto started = std::chrono::steady_clock::now();
    Result<IndexPlan> plan = planIndex(library, options.paths);
    if (!plan)
        return plan.error();
    // Workers read and notate; this thread alone writes, one file per transaction.
    ResultQueue results;
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i = next++; i < plan->files.size(); i = next++)
            results.push(indexFile(*plan, i));
    };
    const unsigned threads = std::clamp<unsigned>(
        options.threads ? options.threads : std::thread::hardware_concurrency(), 1, 256);
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
        pool.emplace_back(work);
    IndexReport report;
    IndexProgress progress{.filesTotal = plan->files.size(), .bytesTotal = plan->bytes};
    std::optional<Error> failed;
    for (std::size_t done = 0; done < plan->files.size(); ++done) {
        const NotatedFile file = results.pop();
        if (failed)
            continue; // drain the queue so that the workers can finish
        if (Status stored = storeIndexed(library, file, report, progress); !stored)
            failed = stored.error();
        progress.seconds = secondsSince(started);
        if (options.progress)
            options.progress(progress);
    }
    for (std::thread& thread : pool)
        thread.join();
    if (failed)
        return *failed;
    if (Status forgotten = forgetGone(library, plan->roots, report); !forgotten)
        return forgotten.error();
    report.seconds = secondsSince(started);
    return report;
}

Result<std::size_t> pruneLibrary(LibraryDb& library) {
    Result<std::vector<std::string>> gone = gonePaths(library, {});
    if (!gone)
        return gone.error();
    for (const std::string& path : *gone)
        if (Status forgotten = library.forget(path); !forgotten)
            return forgotten.error();
    return gone->size();
}

} // namespace kg::core
