// Data files of training samples. The byte layout is specified in docs/learning.md ("Data files"); this file and
// that section change together, and every layout change increments DatasetHeader::kFormatVersion.

#include "ompl_dirt/learning/Dataset.h"

#include "BinaryIo.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <limits>
#include <sys/file.h>
#include <system_error>
#include <unistd.h>

namespace fs = std::filesystem;

namespace ompl_dirt
{
    namespace
    {
        using namespace binary_io;

        constexpr char kMagic[8] = {'O', 'D', 'I', 'R', 'T', 'D', 'S', '\0'};
        constexpr std::size_t kHeaderBytesV1 = 72;  ///< format 1: no window offset, heuristic feature cap 20 s
        constexpr std::size_t kHeaderBytes = 88;    ///< format 2 (written): + window offset, heuristic feature cap

        /// The header's size in a file of format `version` (1 or 2).
        std::size_t headerBytesOf(std::uint32_t version)
        {
            return version == 1 ? kHeaderBytesV1 : kHeaderBytes;
        }
        constexpr std::size_t kVersionEnd = 12;     ///< magic and format version: enough to reject other versions
        constexpr std::size_t kCountOffset = 64;    ///< the sample count, patched by commit()
        constexpr std::size_t kFileBuffer = 1 << 20;
        // Sanity limits for headers read from disk: far above any real data, far below any overflow.
        constexpr std::uint32_t kMaxStateFeatures = 4096, kMaxSetSize = 1024;

        // ---- Header ------------------------------------------------------------------------------------------

        std::size_t cellsOf(const DatasetHeader &h)
        {
            return static_cast<std::size_t>(h.maps.size) * h.maps.size;
        }
        /// float32 values of one sample: state, occupancy, heuristic, maneuvers.
        std::size_t valuesPerSample(const DatasetHeader &h)
        {
            return h.stateFeatures + 2 * cellsOf(h) + static_cast<std::size_t>(h.setSize) * 3;
        }
        std::uint64_t bytesPerSample(const DatasetHeader &h)
        {
            return 4 * static_cast<std::uint64_t>(valuesPerSample(h));
        }

        void encodeHeader(const DatasetHeader &h, std::uint64_t count, unsigned char *out)
        {
            std::memcpy(out, kMagic, sizeof kMagic);
            putU32(out + 8, DatasetHeader::kFormatVersion);  // always this build's layout
            putU32(out + 12, h.maps.size);
            putF64(out + 16, h.maps.resolution);
            putU32(out + 24, h.maps.robotFrame ? 1 : 0);
            putU32(out + 28, h.stateFeatures);
            putU32(out + 32, h.setSize);
            putU32(out + 36, h.minSteps);
            putU32(out + 40, h.maxSteps);
            putU32(out + 44, 0);  // reserved, keeps the doubles 8-byte aligned
            putF64(out + 48, h.propagationStep);
            putF64(out + 56, h.maxAcceleration);
            putU64(out + kCountOffset, count);
            putF64(out + 72, h.maps.forwardOffset);
            putF64(out + 80, h.maps.heuristicCap);
        }

        /// The first field of the header that makes no sense, or an empty string.
        std::string headerProblem(const DatasetHeader &h)
        {
            if (h.formatVersion != 1 && h.formatVersion != DatasetHeader::kFormatVersion)
                return "format version " + std::to_string(h.formatVersion) + " (this build writes version " +
                       std::to_string(DatasetHeader::kFormatVersion) + " and reads versions 1 and 2)";
            try
            {
                h.maps.validate();
            }
            catch (const std::invalid_argument &e)
            {
                return e.what();
            }
            if (h.stateFeatures < 1 || h.stateFeatures > kMaxStateFeatures)
                return "state feature count " + std::to_string(h.stateFeatures) + " is not 1 to " +
                       std::to_string(kMaxStateFeatures);
            if (h.setSize < 1 || h.setSize > kMaxSetSize)
                return "set size " + std::to_string(h.setSize) + " is not 1 to " + std::to_string(kMaxSetSize);
            if (h.minSteps < 1 || h.maxSteps < h.minSteps)
                return "step range " + std::to_string(h.minSteps) + " to " + std::to_string(h.maxSteps) +
                       " is not 1 <= min <= max";
            if (!(std::isfinite(h.propagationStep) && h.propagationStep > 0))
                return "propagation step is not finite and > 0";
            if (!(std::isfinite(h.maxAcceleration) && h.maxAcceleration > 0))
                return "max acceleration is not finite and > 0";
            return {};
        }

        [[noreturn]] void fail(const std::string &path, const std::string &problem)
        {
            throw DatasetError(path + ": " + problem);
        }

        std::string systemError(int error)
        {
            return std::generic_category().message(error);
        }

        struct FileCloser
        {
            void operator()(std::FILE *f) const
            {
                std::fclose(f);
            }
        };
        using File = std::unique_ptr<std::FILE, FileCloser>;

        /// An open, checked data file positioned at its first sample.
        struct OpenedFile
        {
            File file;
            DatasetHeader header;
        };

        /// Opens `path` and checks, in this order: it exists and is a regular file; it is not empty; the magic;
        /// the format version; the rest of the header; the file size against the sample count.
        OpenedFile openDataFile(const std::string &path)
        {
            std::error_code error;
            const fs::file_status status = fs::status(path, error);
            if (!fs::exists(status))
                fail(path, "no such data file");
            if (fs::is_directory(status))
                fail(path, "is a directory, not a data file");
            const std::uintmax_t size = fs::file_size(path, error);
            if (error)
                fail(path, "cannot read the file size: " + error.message());

            OpenedFile opened;
            opened.file.reset(std::fopen(path.c_str(), "rb"));
            if (!opened.file)
                fail(path, "cannot open: " + systemError(errno));
            if (size == 0)
                fail(path, "empty file (0 bytes), not an ompl_dirt data file");

            unsigned char bytes[kHeaderBytes] = {};
            const std::size_t got = std::fread(bytes, 1, kHeaderBytes, opened.file.get());
            if (got < sizeof kMagic || std::memcmp(bytes, kMagic, sizeof kMagic) != 0)
                fail(path, "not an ompl_dirt data file (it does not start with the magic \"ODIRTDS\")");
            if (got < kVersionEnd)
                fail(path, "truncated header (" + std::to_string(got) + " of " + std::to_string(kHeaderBytes) +
                               " bytes)");
            DatasetHeader &h = opened.header;
            h.formatVersion = getU32(bytes + 8);
            if (h.formatVersion != 1 && h.formatVersion != DatasetHeader::kFormatVersion)
                fail(path, "data format version " + std::to_string(h.formatVersion) +
                               ", but this build reads only versions 1 and " +
                               std::to_string(DatasetHeader::kFormatVersion));
            const std::size_t headerBytes = headerBytesOf(h.formatVersion);
            if (got < headerBytes)
                fail(path, "truncated header (" + std::to_string(got) + " of " + std::to_string(headerBytes) +
                               " bytes)");
            h.maps.size = getU32(bytes + 12);
            h.maps.resolution = getF64(bytes + 16);
            const std::uint32_t frame = getU32(bytes + 24);
            h.maps.robotFrame = frame == 1;
            h.stateFeatures = getU32(bytes + 28);
            h.setSize = getU32(bytes + 32);
            h.minSteps = getU32(bytes + 36);
            h.maxSteps = getU32(bytes + 40);
            h.propagationStep = getF64(bytes + 48);
            h.maxAcceleration = getF64(bytes + 56);
            h.sampleCount = getU64(bytes + kCountOffset);
            // Format 1 files are read as format 2 with its defaults: the window centred on the robot, the
            // heuristic feature capped at 20 s.
            h.maps.forwardOffset = h.formatVersion == 1 ? kFormat1ForwardOffset : getF64(bytes + 72);
            h.maps.heuristicCap = h.formatVersion == 1 ? kFormat1HeuristicCap : getF64(bytes + 80);
            if (std::fseek(opened.file.get(), static_cast<long>(headerBytes), SEEK_SET) != 0)
                fail(path, "cannot seek to the first sample: " + systemError(errno));
            if (frame > 1)
                fail(path, "corrupt header: map frame flag " + std::to_string(frame) + " is neither 0 nor 1");
            const std::string problem = headerProblem(h);
            if (!problem.empty())
                fail(path, "corrupt header: " + problem);

            const std::uint64_t sampleBytes = bytesPerSample(h);
            const std::uint64_t payload = static_cast<std::uint64_t>(size) - headerBytes;
            const std::string counted = std::to_string(h.sampleCount) + " samples of " + std::to_string(sampleBytes) +
                                        " bytes";
            if (h.sampleCount > payload / sampleBytes)
                fail(path, "truncated: the header counts " + counted + " after its " + std::to_string(headerBytes) +
                               " bytes, but the file has " + std::to_string(size) + " bytes");
            if (payload != h.sampleCount * sampleBytes)
            {
                if (h.sampleCount == 0)
                    fail(path, "never committed: the header counts 0 samples but " + std::to_string(payload) +
                                   " bytes of samples follow (an interrupted writer's file?)");
                fail(path, "corrupt: " + std::to_string(payload - h.sampleCount * sampleBytes) +
                               " bytes follow the " + counted + " that the header counts");
            }
            std::setvbuf(opened.file.get(), nullptr, _IOFBF, kFileBuffer);
            return opened;
        }

        /// Reads the next sample of `opened` as raw bytes into `bytes` (bytesPerSample of its header).
        void readSampleBytes(OpenedFile &opened, const std::string &path, std::vector<unsigned char> &bytes)
        {
            if (std::fread(bytes.data(), 1, bytes.size(), opened.file.get()) != bytes.size())
                fail(path, "truncated while reading (was the file changed during the read?)");
        }

        /// Decodes `count` values of sample `sample` of `path`. A NaN or an infinity is a corrupt file: the writer
        /// never writes one, and training on it would silently give a useless model.
        void decode(const unsigned char *in, std::size_t count, float *out, const std::string &path,
                    std::uint64_t sample)
        {
            for (std::size_t k = 0; k < count; ++k)
            {
                out[k] = getF32(in + 4 * k);
                if (!std::isfinite(out[k]))
                    fail(path, "corrupt: sample " + std::to_string(sample) + " holds a non-finite value (" +
                                   (std::isnan(out[k]) ? "NaN" : "infinity") + ")");
            }
        }

        /// Headers of all `paths`, checked to agree with the first; throws naming the first offender.
        std::vector<DatasetHeader> agreeingHeaders(const std::vector<std::string> &paths)
        {
            if (paths.empty())
                throw DatasetError("readDatasets: no data files given");
            std::vector<DatasetHeader> headers;
            for (const std::string &path : paths)
            {
                headers.push_back(openDataFile(path).header);
                const std::string difference = datasetHeaderDifference(headers.front(), headers.back());
                if (!difference.empty())
                    fail(path, "header disagrees with " + paths.front() + "'s: " + difference);
            }
            return headers;
        }
    }  // namespace

    // ---- Headers -----------------------------------------------------------------------------------------------

    std::string datasetHeaderDifference(const DatasetHeader &a, const DatasetHeader &b)
    {
        const auto text = [](auto x, auto y) {
            return binary_io::shortestDecimal(x) + " vs " + binary_io::shortestDecimal(y);
        };
        if (a.maps.size != b.maps.size)
            return "map size " + text(a.maps.size, b.maps.size);
        if (a.maps.resolution != b.maps.resolution)
            return "map resolution " + text(a.maps.resolution, b.maps.resolution);
        if (a.maps.robotFrame != b.maps.robotFrame)
            return std::string("map frame ") + (a.maps.robotFrame ? "robot" : "world") + " vs " +
                   (b.maps.robotFrame ? "robot" : "world");
        if (a.maps.forwardOffset != b.maps.forwardOffset)
            return "map forward offset " + text(a.maps.forwardOffset, b.maps.forwardOffset);
        if (a.maps.heuristicCap != b.maps.heuristicCap)
            return "heuristic feature cap " + text(a.maps.heuristicCap, b.maps.heuristicCap);
        if (a.stateFeatures != b.stateFeatures)
            return "state feature count " + text(a.stateFeatures, b.stateFeatures);
        if (a.setSize != b.setSize)
            return "set size " + text(a.setSize, b.setSize);
        if (a.minSteps != b.minSteps || a.maxSteps != b.maxSteps)
            return "step range " + std::to_string(a.minSteps) + "-" + std::to_string(a.maxSteps) + " vs " +
                   std::to_string(b.minSteps) + "-" + std::to_string(b.maxSteps);
        if (a.propagationStep != b.propagationStep)
            return "propagation step " + text(a.propagationStep, b.propagationStep);
        if (a.maxAcceleration != b.maxAcceleration)
            return "max acceleration " + text(a.maxAcceleration, b.maxAcceleration);
        return {};
    }

    // ---- Writer --------------------------------------------------------------------------------------------------

    struct DatasetWriter::Impl
    {
        std::string path, partialPath;
        DatasetHeader header;
        File file;
        std::uint64_t count = 0;
        bool committed = false;
        std::vector<unsigned char> buffer;  ///< one encoded sample

        ~Impl()
        {
            if (!committed)
            {
                file.reset();
                std::error_code ignored;
                fs::remove(partialPath, ignored);
            }
        }

        void checkWritten(bool ok) const
        {
            if (!ok)
                fail(partialPath, "write failed: " + systemError(errno));
        }
    };

    DatasetWriter::DatasetWriter(const std::string &path, const DatasetHeader &header)
      : impl_(std::make_unique<Impl>())
    {
        impl_->path = path;
        impl_->partialPath = path + ".partial";
        impl_->header = header;
        impl_->header.sampleCount = 0;
        impl_->committed = true;  // nothing of ours to remove until we hold the partial file
        const std::string problem = headerProblem(impl_->header);
        if (!problem.empty())
            fail(path, "cannot write a data file with this header: " + problem);
        // Locked before it is truncated: two writers of one path (say, overlapping --worlds ranges) would
        // otherwise interleave their samples in one file. A stale partial file of a dead process has no lock.
        const int fd = ::open(impl_->partialPath.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
        if (fd < 0)
            fail(impl_->partialPath, "cannot create: " + systemError(errno));
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
        {
            const int error = errno;
            ::close(fd);
            fail(impl_->partialPath, error == EWOULDBLOCK ? "another writer is writing this file"
                                                          : "cannot lock: " + systemError(error));
        }
        impl_->file.reset(::fdopen(fd, "wb"));
        if (!impl_->file)
        {
            const int error = errno;
            ::close(fd);
            fail(impl_->partialPath, "cannot open: " + systemError(error));
        }
        impl_->committed = false;
        impl_->checkWritten(::ftruncate(fd, 0) == 0);
        std::setvbuf(impl_->file.get(), nullptr, _IOFBF, kFileBuffer);
        unsigned char bytes[kHeaderBytes];
        encodeHeader(impl_->header, 0, bytes);
        impl_->checkWritten(std::fwrite(bytes, 1, kHeaderBytes, impl_->file.get()) == kHeaderBytes);
        impl_->buffer.resize(bytesPerSample(impl_->header));
    }

    DatasetWriter::~DatasetWriter() = default;
    DatasetWriter::DatasetWriter(DatasetWriter &&) noexcept = default;
    DatasetWriter &DatasetWriter::operator=(DatasetWriter &&) noexcept = default;

    void DatasetWriter::append(const TrainingSample &sample)
    {
        if (!impl_)
            throw DatasetError("DatasetWriter: append() on a moved-from writer");
        Impl &w = *impl_;
        if (w.committed)
            fail(w.path, "append() after commit()");
        const DatasetHeader &h = w.header;
        const std::size_t cells = cellsOf(h);
        const auto checkSize = [&](const std::vector<float> &values, std::size_t expected, const char *what) {
            if (values.size() != expected)
                fail(w.path, std::string("sample ") + std::to_string(w.count) + ": " + what + " has " +
                                 std::to_string(values.size()) + " values, the header wants " +
                                 std::to_string(expected));
        };
        checkSize(sample.state, h.stateFeatures, "state");
        checkSize(sample.occupancy, cells, "occupancy");
        checkSize(sample.heuristic, cells, "heuristic");
        checkSize(sample.maneuvers, static_cast<std::size_t>(h.setSize) * 3, "maneuvers");

        unsigned char *out = w.buffer.data();
        for (const auto *values : {&sample.state, &sample.occupancy, &sample.heuristic, &sample.maneuvers})
            for (const float v : *values)
            {
                if (!std::isfinite(v))
                    fail(w.path, "sample " + std::to_string(w.count) + " holds a non-finite value");
                putF32(out, v);
                out += 4;
            }
        w.checkWritten(std::fwrite(w.buffer.data(), 1, w.buffer.size(), w.file.get()) == w.buffer.size());
        ++w.count;
    }

    std::uint64_t DatasetWriter::count() const
    {
        return impl_ ? impl_->count : 0;
    }

    void DatasetWriter::commit()
    {
        if (!impl_)
            throw DatasetError("DatasetWriter: commit() on a moved-from writer");
        Impl &w = *impl_;
        if (w.committed)
            fail(w.path, "commit() called twice");
        unsigned char bytes[8];
        putU64(bytes, w.count);
        std::FILE *f = w.file.get();
        w.checkWritten(std::fflush(f) == 0 && std::fseek(f, static_cast<long>(kCountOffset), SEEK_SET) == 0 &&
                       std::fwrite(bytes, 1, sizeof bytes, f) == sizeof bytes && std::fflush(f) == 0);
        // On disk before the rename, so that a crash cannot leave a complete name over incomplete contents.
        w.checkWritten(::fsync(::fileno(f)) == 0);
        w.checkWritten(std::fclose(w.file.release()) == 0);
        std::error_code error;
        fs::rename(w.partialPath, w.path, error);
        if (error)
            fail(w.path, "cannot rename " + w.partialPath + " to it: " + error.message());
        w.committed = true;
    }

    // ---- Readers -------------------------------------------------------------------------------------------------

    DatasetHeader readDatasetHeader(const std::string &path)
    {
        return openDataFile(path).header;
    }

    Dataset readDatasets(const std::vector<std::string> &paths)
    {
        const std::vector<DatasetHeader> headers = agreeingHeaders(paths);
        Dataset data;
        data.header = headers.front();
        std::uint64_t total = 0;
        for (const DatasetHeader &h : headers)
            total += h.sampleCount;
        data.header.sampleCount = total;
        const DatasetHeader &h = data.header;
        const std::size_t cells = cellsOf(h), setValues = static_cast<std::size_t>(h.setSize) * 3;
        data.states.resize(total * h.stateFeatures);
        data.occupancy.resize(total * cells);
        data.heuristic.resize(total * cells);
        data.maneuvers.resize(total * setValues);

        std::vector<unsigned char> bytes(bytesPerSample(h));
        std::uint64_t k = 0;
        for (const std::string &path : paths)
        {
            OpenedFile opened = openDataFile(path);
            for (std::uint64_t i = 0; i < opened.header.sampleCount; ++i, ++k)
            {
                readSampleBytes(opened, path, bytes);
                const unsigned char *in = bytes.data();
                decode(in, h.stateFeatures, data.states.data() + k * h.stateFeatures, path, i);
                in += 4 * h.stateFeatures;
                decode(in, cells, data.occupancy.data() + k * cells, path, i);
                in += 4 * cells;
                decode(in, cells, data.heuristic.data() + k * cells, path, i);
                in += 4 * cells;
                decode(in, setValues, data.maneuvers.data() + k * setValues, path, i);
            }
        }
        if (k != total)
            throw DatasetError(paths.front() + ": the files changed while they were read");
        return data;
    }

    std::uint64_t mergeDatasets(const std::vector<std::string> &inputs, const std::string &output)
    {
        const std::vector<DatasetHeader> headers = agreeingHeaders(inputs);
        const DatasetHeader &h = headers.front();
        const std::size_t cells = cellsOf(h);
        TrainingSample sample;
        sample.state.resize(h.stateFeatures);
        sample.occupancy.resize(cells);
        sample.heuristic.resize(cells);
        sample.maneuvers.resize(static_cast<std::size_t>(h.setSize) * 3);
        std::vector<unsigned char> bytes(bytesPerSample(h));

        DatasetWriter writer(output, h);
        for (const std::string &path : inputs)
        {
            OpenedFile opened = openDataFile(path);
            for (std::uint64_t i = 0; i < opened.header.sampleCount; ++i)
            {
                readSampleBytes(opened, path, bytes);
                const unsigned char *in = bytes.data();
                for (std::vector<float> *values : {&sample.state, &sample.occupancy, &sample.heuristic, &sample.maneuvers})
                {
                    decode(in, values->size(), values->data(), path, i);
                    in += 4 * values->size();
                }
                writer.append(sample);
            }
        }
        writer.commit();
        return writer.count();
    }

    std::vector<std::string> dataFilesIn(const std::vector<std::string> &inputs, const std::string &output)
    {
        std::vector<std::string> files;
        std::error_code error;
        for (const std::string &input : inputs)
        {
            if (!fs::is_directory(input, error))
            {
                files.push_back(input);  // missing or unreadable files are reported by the reader
                continue;
            }
            std::vector<std::string> found;
            for (const fs::directory_entry &entry : fs::directory_iterator(input, error))
            {
                std::error_code ignored;  // equivalent() fails when `output` does not exist yet: not the same
                if (entry.path().extension() == ".ods" && entry.is_regular_file(ignored) &&
                    !fs::equivalent(entry.path(), output, ignored))
                    found.push_back(entry.path().string());
            }
            if (error)
                throw DatasetError(input + ": cannot list the directory: " + error.message());
            if (found.empty())
                throw DatasetError(input + ": a directory without .ods data files");
            std::sort(found.begin(), found.end());
            files.insert(files.end(), found.begin(), found.end());
        }
        return files;
    }
}  // namespace ompl_dirt
