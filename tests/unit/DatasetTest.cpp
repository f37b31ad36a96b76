#include "ompl_dirt/learning/Dataset.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

using namespace ompl_dirt;
namespace fs = std::filesystem;

namespace
{
    /// A fresh directory per test, removed afterwards.
    class DatasetTest : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
            dir_ = fs::temp_directory_path() /
                   ("ompl_dirt_dataset_" + std::to_string(::getpid()) + "_" + info->name());
            fs::remove_all(dir_);
            fs::create_directories(dir_);
        }
        void TearDown() override
        {
            fs::remove_all(dir_);
        }
        std::string path(const std::string &name) const
        {
            return (dir_ / name).string();
        }

        fs::path dir_;
    };

    DatasetHeader smallHeader(std::uint32_t mapSize = 4)
    {
        DatasetHeader header;
        header.maps = {mapSize, 0.5, false};
        header.setSize = 3;
        header.minSteps = 2;
        header.maxSteps = 40;
        header.propagationStep = 0.05;
        header.maxAcceleration = 0.3;
        return header;
    }

    std::vector<TrainingSample> randomSamples(const DatasetHeader &h, std::size_t count, std::uint32_t seed)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<float> u(-3.0f, 3.0f);
        const auto fill = [&](std::size_t n) {
            std::vector<float> v(n);
            for (float &x : v)
                x = u(rng);
            return v;
        };
        std::vector<TrainingSample> samples(count);
        for (TrainingSample &s : samples)
        {
            s.state = fill(h.stateFeatures);
            s.occupancy = fill(h.maps.size * h.maps.size);
            s.heuristic = fill(h.maps.size * h.maps.size);
            s.maneuvers = fill(h.setSize * 3);
        }
        return samples;
    }

    void writeFile(const std::string &path, const DatasetHeader &header, const std::vector<TrainingSample> &samples)
    {
        DatasetWriter writer(path, header);
        for (const TrainingSample &s : samples)
            writer.append(s);
        writer.commit();
    }

    /// Sample k of `data` equals `s` exactly.
    void expectSample(const Dataset &data, std::size_t k, const TrainingSample &s)
    {
        const auto slice = [k](const std::vector<float> &v, std::size_t width) {
            return std::vector<float>(v.begin() + static_cast<long>(k * width),
                                      v.begin() + static_cast<long>((k + 1) * width));
        };
        EXPECT_EQ(slice(data.states, s.state.size()), s.state) << "sample " << k;
        EXPECT_EQ(slice(data.occupancy, s.occupancy.size()), s.occupancy) << "sample " << k;
        EXPECT_EQ(slice(data.heuristic, s.heuristic.size()), s.heuristic) << "sample " << k;
        EXPECT_EQ(slice(data.maneuvers, s.maneuvers.size()), s.maneuvers) << "sample " << k;
    }

    std::vector<unsigned char> readBytes(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    void writeBytes(const std::string &path, const std::vector<unsigned char> &bytes)
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char *>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    }

    /// Expects readDatasets({paths}) and, for a single path, readDatasetHeader to throw DatasetError whose message
    /// starts with `culprit` and contains `problem`.
    void expectError(const std::vector<std::string> &paths, const std::string &culprit, const std::string &problem)
    {
        try
        {
            readDatasets(paths);
            ADD_FAILURE() << "no DatasetError for " << culprit;
        }
        catch (const DatasetError &e)
        {
            const std::string what = e.what();
            EXPECT_EQ(what.rfind(culprit + ": ", 0), 0u) << what;
            EXPECT_NE(what.find(problem), std::string::npos) << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        }
        if (paths.size() == 1)
        {
            EXPECT_THROW(readDatasetHeader(paths.front()), DatasetError);
        }
    }
}  // namespace

TEST_F(DatasetTest, RoundTripIsExact)
{
    const DatasetHeader header = smallHeader();
    const auto samples = randomSamples(header, 37, 1);
    writeFile(path("a.ods"), header, samples);

    const DatasetHeader read = readDatasetHeader(path("a.ods"));
    EXPECT_EQ(read.formatVersion, DatasetHeader::kFormatVersion);
    EXPECT_EQ(read.maps, header.maps);
    EXPECT_EQ(read.stateFeatures, header.stateFeatures);
    EXPECT_EQ(read.setSize, header.setSize);
    EXPECT_EQ(read.minSteps, header.minSteps);
    EXPECT_EQ(read.maxSteps, header.maxSteps);
    EXPECT_EQ(read.propagationStep, header.propagationStep);
    EXPECT_EQ(read.maxAcceleration, header.maxAcceleration);
    EXPECT_EQ(read.sampleCount, 37u);

    const Dataset data = readDatasets({path("a.ods")});
    EXPECT_EQ(data.header.sampleCount, 37u);
    EXPECT_EQ(data.header.maps, header.maps);
    ASSERT_EQ(data.states.size(), 37u * header.stateFeatures);
    ASSERT_EQ(data.occupancy.size(), 37u * 16);
    ASSERT_EQ(data.heuristic.size(), 37u * 16);
    ASSERT_EQ(data.maneuvers.size(), 37u * 9);
    for (std::size_t k = 0; k < samples.size(); ++k)
        expectSample(data, k, samples[k]);
}

TEST_F(DatasetTest, ByteLayoutIsTheDocumentedOne)
{
    // docs/learning.md, "Data files": magic, version at 8, ..., count at 64, window offset at 72, heuristic cap at
    // 80, samples from 88, little-endian.
    DatasetHeader header = smallHeader();
    header.maps.forwardOffset = 0.75;
    header.maps.heuristicCap = 60;
    auto samples = randomSamples(header, 2, 2);
    samples[0].state[0] = 1.0f;  // 0x3f800000
    writeFile(path("a.ods"), header, samples);
    const std::vector<unsigned char> bytes = readBytes(path("a.ods"));
    const std::size_t sampleBytes = 4 * (header.stateFeatures + 2 * 16 + 3 * 3);
    ASSERT_EQ(bytes.size(), 88 + 2 * sampleBytes);
    EXPECT_EQ(std::memcmp(bytes.data(), "ODIRTDS\0", 8), 0);
    const auto u32 = [&bytes](std::size_t at) {
        return bytes[at] | bytes[at + 1] << 8 | bytes[at + 2] << 16 | static_cast<std::uint32_t>(bytes[at + 3]) << 24;
    };
    const auto f64 = [&bytes](std::size_t at) {
        std::uint64_t bits = 0;
        for (int b = 7; b >= 0; --b)
            bits = bits << 8 | bytes[at + b];
        double v;
        std::memcpy(&v, &bits, 8);
        return v;
    };
    EXPECT_EQ(u32(8), 2u);    // format version
    EXPECT_EQ(u32(12), 4u);   // map size
    EXPECT_EQ(f64(16), 0.5);  // map resolution
    EXPECT_EQ(u32(24), 0u);   // robot frame
    EXPECT_EQ(u32(28), header.stateFeatures);
    EXPECT_EQ(u32(32), 3u);   // set size
    EXPECT_EQ(u32(36), 2u);   // min steps
    EXPECT_EQ(u32(40), 40u);  // max steps
    EXPECT_EQ(u32(44), 0u);   // reserved
    EXPECT_EQ(f64(48), 0.05);
    EXPECT_EQ(f64(56), 0.3);
    EXPECT_EQ(u32(64), 2u);   // sample count, low half
    EXPECT_EQ(u32(68), 0u);
    EXPECT_EQ(f64(72), 0.75);         // window offset
    EXPECT_EQ(f64(80), 60.0);         // heuristic cap
    EXPECT_EQ(u32(88), 0x3f800000u);  // first value of the first sample
}

TEST_F(DatasetTest, ReadDatasetsConcatenatesInOrder)
{
    const DatasetHeader header = smallHeader();
    const auto first = randomSamples(header, 10, 3), second = randomSamples(header, 5, 4);
    writeFile(path("a.ods"), header, first);
    writeFile(path("b.ods"), header, second);
    writeFile(path("empty.ods"), header, {});  // zero samples is a valid file

    const Dataset data = readDatasets({path("a.ods"), path("empty.ods"), path("b.ods")});
    ASSERT_EQ(data.header.sampleCount, 15u);
    for (std::size_t k = 0; k < 10; ++k)
        expectSample(data, k, first[k]);
    for (std::size_t k = 0; k < 5; ++k)
        expectSample(data, 10 + k, second[k]);

    EXPECT_EQ(mergeDatasets({path("a.ods"), path("b.ods")}, path("merged.ods")), 15u);
    const Dataset merged = readDatasets({path("merged.ods")});
    EXPECT_EQ(merged.states, data.states);
    EXPECT_EQ(merged.occupancy, data.occupancy);
    EXPECT_EQ(merged.heuristic, data.heuristic);
    EXPECT_EQ(merged.maneuvers, data.maneuvers);
    EXPECT_FALSE(fs::exists(path("merged.ods.partial")));
}

TEST_F(DatasetTest, UncommittedWriterLeavesNoFile)
{
    const DatasetHeader header = smallHeader();
    {
        DatasetWriter writer(path("a.ods"), header);
        for (const TrainingSample &s : randomSamples(header, 3, 5))
            writer.append(s);
        EXPECT_EQ(writer.count(), 3u);
        EXPECT_FALSE(fs::exists(path("a.ods")));  // never a truncated file under the final name
        EXPECT_TRUE(fs::exists(path("a.ods.partial")));
    }
    EXPECT_FALSE(fs::exists(path("a.ods")));
    EXPECT_FALSE(fs::exists(path("a.ods.partial")));

    // A moved writer commits once, under the original name; the moved-from one removes nothing.
    DatasetWriter first(path("b.ods"), header);
    first.append(randomSamples(header, 1, 6).front());
    DatasetWriter second(std::move(first));
    second.commit();
    EXPECT_EQ(readDatasetHeader(path("b.ods")).sampleCount, 1u);
    EXPECT_THROW(second.commit(), DatasetError);
    EXPECT_THROW(second.append(randomSamples(header, 1, 6).front()), DatasetError);
}

TEST_F(DatasetTest, AppendChecksTheSample)
{
    const DatasetHeader header = smallHeader();
    DatasetWriter writer(path("a.ods"), header);
    TrainingSample good = randomSamples(header, 1, 7).front();
    for (std::vector<float> TrainingSample::*field :
         {&TrainingSample::state, &TrainingSample::occupancy, &TrainingSample::heuristic, &TrainingSample::maneuvers})
    {
        TrainingSample bad = good;
        (bad.*field).push_back(0.0f);
        EXPECT_THROW(writer.append(bad), DatasetError);
    }
    TrainingSample nan = good;
    nan.heuristic[3] = std::nanf("");
    EXPECT_THROW(writer.append(nan), DatasetError);
    EXPECT_EQ(writer.count(), 0u);
    writer.append(good);
    EXPECT_EQ(writer.count(), 1u);

    DatasetHeader broken = header;
    broken.maps.size = 0;
    EXPECT_THROW(DatasetWriter(path("b.ods"), broken), DatasetError);
    EXPECT_THROW(DatasetWriter(path("no_such_dir/c.ods"), header), DatasetError);
}

TEST_F(DatasetTest, TruncatedFileIsAnError)
{
    const DatasetHeader header = smallHeader();
    writeFile(path("a.ods"), header, randomSamples(header, 4, 8));
    fs::resize_file(path("a.ods"), fs::file_size(path("a.ods")) - 10);
    expectError({path("a.ods")}, path("a.ods"), "truncated");
    fs::resize_file(path("a.ods"), 40);  // inside the header
    expectError({path("a.ods")}, path("a.ods"), "truncated header");
}

TEST_F(DatasetTest, ExtraBytesAreAnError)
{
    const DatasetHeader header = smallHeader();
    writeFile(path("a.ods"), header, randomSamples(header, 4, 8));
    fs::resize_file(path("a.ods"), fs::file_size(path("a.ods")) + 4);
    expectError({path("a.ods")}, path("a.ods"), "corrupt");
}

TEST_F(DatasetTest, ForeignEmptyAndMissingFilesAreErrors)
{
    writeBytes(path("foreign.ods"), std::vector<unsigned char>(200, 'x'));
    expectError({path("foreign.ods")}, path("foreign.ods"), "not an ompl_dirt data file");
    writeBytes(path("short.ods"), {'O', 'D'});
    expectError({path("short.ods")}, path("short.ods"), "not an ompl_dirt data file");
    writeBytes(path("empty.ods"), {});
    expectError({path("empty.ods")}, path("empty.ods"), "empty file");
    expectError({path("missing.ods")}, path("missing.ods"), "no such data file");
    expectError({dir_.string()}, dir_.string(), "directory");
    EXPECT_THROW(readDatasets({}), DatasetError);
}

TEST_F(DatasetTest, OtherFormatVersionIsAnError)
{
    const DatasetHeader header = smallHeader();
    writeFile(path("a.ods"), header, randomSamples(header, 2, 9));
    std::vector<unsigned char> bytes = readBytes(path("a.ods"));
    bytes[8] = 3;  // format version 3, little-endian
    writeBytes(path("a.ods"), bytes);
    expectError({path("a.ods")}, path("a.ods"), "version 3");
}

TEST_F(DatasetTest, TheWindowOffsetAndTheHeuristicCapAreRecorded)
{
    DatasetHeader header = smallHeader();
    header.maps.forwardOffset = 0.75;
    header.maps.heuristicCap = 60;
    const auto samples = randomSamples(header, 3, 4);
    writeFile(path("a.ods"), header, samples);
    const DatasetHeader read = readDatasetHeader(path("a.ods"));
    EXPECT_EQ(read.formatVersion, 2u);
    EXPECT_EQ(read.maps.forwardOffset, 0.75);
    EXPECT_EQ(read.maps.heuristicCap, 60.0);
    const Dataset data = readDatasets({path("a.ods")});
    for (std::size_t k = 0; k < samples.size(); ++k)
        expectSample(data, k, samples[k]);

    // Files of other offsets or caps are not read together.
    DatasetHeader other = header;
    other.maps.forwardOffset = 0;
    EXPECT_EQ(datasetHeaderDifference(header, other), "map forward offset 0.75 vs 0");
    other = header;
    other.maps.heuristicCap = 20;
    EXPECT_EQ(datasetHeaderDifference(header, other), "heuristic feature cap 60 vs 20");
    writeFile(path("b.ods"), other, randomSamples(other, 2, 5));
    expectError({path("a.ods"), path("b.ods")}, path("b.ods"), "heuristic feature cap 60 vs 20");
}

TEST_F(DatasetTest, FormatOneFilesAreReadWithTheirWindowAndCap)
{
    // A format 1 file: the format 2 layout without its last 16 header bytes (offset, cap), version 1.
    const DatasetHeader header = smallHeader();
    const auto samples = randomSamples(header, 5, 6);
    writeFile(path("v2.ods"), header, samples);
    std::vector<unsigned char> bytes = readBytes(path("v2.ods"));
    bytes[8] = 1;
    bytes.erase(bytes.begin() + 72, bytes.begin() + 88);
    writeBytes(path("v1.ods"), bytes);

    const DatasetHeader read = readDatasetHeader(path("v1.ods"));
    EXPECT_EQ(read.formatVersion, 1u);
    EXPECT_EQ(read.maps, header.maps) << "offset 0 and cap 20 s, format 2's defaults";
    EXPECT_EQ(read.sampleCount, 5u);
    const Dataset data = readDatasets({path("v1.ods"), path("v2.ods")});
    ASSERT_EQ(data.header.sampleCount, 10u);
    for (std::size_t k = 0; k < samples.size(); ++k)
    {
        expectSample(data, k, samples[k]);
        expectSample(data, k + 5, samples[k]);
    }

    // A format 1 header cut short is truncated at its own length, 72 bytes.
    bytes.resize(60);
    writeBytes(path("short.ods"), bytes);
    expectError({path("short.ods")}, path("short.ods"), "truncated header (60 of 72 bytes)");
}

TEST_F(DatasetTest, UncommittedFileIsAnError)
{
    // What an interrupted writer leaves under ".partial": a header counting 0 samples, followed by samples.
    const DatasetHeader header = smallHeader();
    writeFile(path("a.ods"), header, randomSamples(header, 2, 10));
    std::vector<unsigned char> bytes = readBytes(path("a.ods"));
    bytes[64] = 0;
    writeBytes(path("a.ods"), bytes);
    expectError({path("a.ods")}, path("a.ods"), "never committed");
}

TEST_F(DatasetTest, NonFiniteValuesAreAnError)
{
    // The writer refuses them, so a NaN on disk is corruption: a reader that passed it on would train on it.
    const DatasetHeader header = smallHeader();
    writeFile(path("a.ods"), header, randomSamples(header, 3, 16));
    std::vector<unsigned char> bytes = readBytes(path("a.ods"));
    const std::size_t sampleBytes = (bytes.size() - 88) / 3;
    const std::size_t nanAt = 88 + 2 * sampleBytes + 8;  // sample 2, its third state feature
    bytes[nanAt] = 0x00, bytes[nanAt + 1] = 0x00, bytes[nanAt + 2] = 0xc0, bytes[nanAt + 3] = 0x7f;  // quiet NaN
    writeBytes(path("a.ods"), bytes);
    writeFile(path("b.ods"), header, randomSamples(header, 1, 17));
    // Two files: readDatasetHeader() reads only the header, which is fine.
    expectError({path("b.ods"), path("a.ods")}, path("a.ods"), "sample 2 holds a non-finite value (NaN)");
    EXPECT_NO_THROW(readDatasetHeader(path("a.ods")));

    try
    {
        mergeDatasets({path("a.ods")}, path("merged.ods"));
        ADD_FAILURE() << "merged a file holding a NaN";
    }
    catch (const DatasetError &e)
    {
        EXPECT_EQ(std::string(e.what()).rfind(path("a.ods") + ": ", 0), 0u) << "names the input: " << e.what();
    }
    EXPECT_FALSE(fs::exists(path("merged.ods")));

    bytes[nanAt + 2] = 0x80;  // +infinity
    writeBytes(path("a.ods"), bytes);
    expectError({path("b.ods"), path("a.ods")}, path("a.ods"), "(infinity)");
}

TEST_F(DatasetTest, MismatchingHeadersAreAnError)
{
    const DatasetHeader header = smallHeader(4);
    writeFile(path("a.ods"), header, randomSamples(header, 2, 11));
    writeFile(path("b.ods"), header, randomSamples(header, 2, 12));
    writeFile(path("small.ods"), smallHeader(3), randomSamples(smallHeader(3), 2, 13));
    expectError({path("a.ods"), path("b.ods"), path("small.ods")}, path("small.ods"), "map size 4 vs 3");

    DatasetHeader robot = header;
    robot.maps.robotFrame = true;
    writeFile(path("robot.ods"), robot, randomSamples(robot, 1, 14));
    expectError({path("a.ods"), path("robot.ods")}, path("robot.ods"), "map frame world vs robot");

    DatasetHeader steps = header;
    steps.maxSteps = 50;
    writeFile(path("steps.ods"), steps, randomSamples(steps, 1, 15));
    expectError({path("a.ods"), path("steps.ods")}, path("steps.ods"), "step range");
    EXPECT_THROW(mergeDatasets({path("a.ods"), path("steps.ods")}, path("merged.ods")), DatasetError);
    EXPECT_FALSE(fs::exists(path("merged.ods")));
    EXPECT_FALSE(fs::exists(path("merged.ods.partial")));
}

TEST_F(DatasetTest, OneWriterPerPath)
{
    const DatasetHeader header = smallHeader();
    const auto samples = randomSamples(header, 3, 16);
    // A stale partial file (a writer that died) is taken over.
    writeBytes(path("a.ods.partial"), std::vector<unsigned char>(5000, 'x'));
    DatasetWriter first(path("a.ods"), header);
    first.append(samples[0]);
    // A second live writer of the same path is refused and leaves the first one's file alone.
    try
    {
        DatasetWriter second(path("a.ods"), header);
        ADD_FAILURE() << "a second writer of a.ods was allowed";
    }
    catch (const DatasetError &e)
    {
        EXPECT_NE(std::string(e.what()).find("another writer"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::exists(path("a.ods.partial")));
    first.append(samples[1]);
    first.append(samples[2]);
    first.commit();
    const Dataset data = readDatasets({path("a.ods")});
    ASSERT_EQ(data.header.sampleCount, 3u);
    for (std::size_t k = 0; k < 3; ++k)
        expectSample(data, k, samples[k]);
}

TEST(DatasetHeaders, DifferenceNamesTheFirstDifferingField)
{
    const DatasetHeader a = smallHeader();
    DatasetHeader b = a;
    b.sampleCount = 99;
    EXPECT_EQ(datasetHeaderDifference(a, b), "") << "the count is not part of the recipe";
    b.maps.resolution = 0.1;
    EXPECT_EQ(datasetHeaderDifference(a, b), "map resolution 0.5 vs 0.1");
    b = a;
    b.maps.robotFrame = true;
    EXPECT_EQ(datasetHeaderDifference(a, b), "map frame world vs robot");
    b = a;
    b.minSteps = 1;
    EXPECT_EQ(datasetHeaderDifference(a, b), "step range 2-40 vs 1-40");
    b = a;
    b.maxAcceleration = 0.30000000000000004;
    EXPECT_EQ(datasetHeaderDifference(a, b), "max acceleration 0.3 vs 0.30000000000000004");
}

TEST_F(DatasetTest, DataFilesInExpandsDirectoriesInNameOrder)
{
    fs::create_directories(dir_ / "shards");
    for (const char *name : {"b.ods", "a.ods", "c.txt", "out.ods"})
        std::ofstream((dir_ / "shards" / name).string()) << "x";
    const std::string out = path("shards/out.ods");
    const std::vector<std::string> files = dataFilesIn({path("single.ods"), path("shards")}, out);
    EXPECT_EQ(files, (std::vector<std::string>{path("single.ods"), path("shards/a.ods"), path("shards/b.ods")}));
    fs::create_directories(dir_ / "empty");
    EXPECT_THROW(dataFilesIn({path("empty")}, out), DatasetError);
}
