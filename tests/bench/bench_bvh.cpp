// BVH reading (MB/s) and forward kinematics (node transforms per second).

#include "benchfiles.h"

#include "bvh/bvhreader.h"
#include "bvh/skeleton.h"
#include "kinematics/batchkinematics.h"
#include "kinematics/forwardkinematics.h"

#include <benchmark/benchmark.h>
#include <filesystem>

using namespace kg;

namespace {

void readFile(benchmark::State& state, const std::string& path) {
    const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
    for (auto _ : state) {
        core::Result<core::Clip> clip = core::readBvhFile(path);
        if (!clip)
            state.SkipWithError(clip.error().format().c_str());
        benchmark::DoNotOptimize(clip);
    }
    state.SetBytesProcessed(state.iterations() * bytes);
}

void BM_ReadLadder(benchmark::State& state) {
    readFile(state, bench::ladderPath());
}
void BM_Read100MB(benchmark::State& state) {
    readFile(state, bench::largeFilePath(100));
}

void BM_ForwardKinematics(benchmark::State& state) {
    core::Clip clip = core::readBvhFile(bench::ladderPath()).value();
    core::Skeleton skeleton = core::compileSkeleton(clip).value();
    std::vector<glm::dvec3> positions(skeleton.size());
    std::vector<glm::dmat3> rotations(skeleton.size());
    std::size_t frame = 0;
    for (auto _ : state) {
        core::ForwardKinematicsJob job{
            &skeleton, {clip.frame(frame), clip.channelCount()}, positions, rotations};
        benchmark::DoNotOptimize(job.run());
        benchmark::ClobberMemory();
        frame = frame + 1 == clip.frameCount ? 0 : frame + 1;
    }
    state.counters["node_transforms_per_s"] = benchmark::Counter(
        static_cast<double>(state.iterations() * skeleton.size()), benchmark::Counter::kIsRate);
}

void BM_ForwardKinematicsFourFrames(benchmark::State& state) {
    core::Clip clip = core::readBvhFile(bench::ladderPath()).value();
    core::Skeleton skeleton = core::compileSkeleton(clip).value();
    core::BatchForwardKinematics batch(skeleton);
    std::size_t frame = 0;
    for (auto _ : state) {
        const double* rows[4];
        for (std::size_t lane = 0; lane < 4; ++lane)
            rows[lane] = clip.frame((frame + lane) % clip.frameCount);
        batch.run(rows);
        benchmark::ClobberMemory();
        frame = (frame + 4) % clip.frameCount;
    }
    state.counters["node_transforms_per_s"] = benchmark::Counter(
        static_cast<double>(state.iterations() * 4 * skeleton.size()), benchmark::Counter::kIsRate);
}

} // namespace

BENCHMARK(BM_ForwardKinematicsFourFrames);
BENCHMARK(BM_ReadLadder)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Read100MB)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ForwardKinematics);
