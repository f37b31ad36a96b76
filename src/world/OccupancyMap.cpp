#include "ompl_dirt/world/OccupancyMap.h"

#include <ompl/util/Console.h>
#include <png.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

namespace ompl_dirt
{
    namespace
    {
        [[noreturn]] void fail(const std::string &source, const std::string &problem)
        {
            throw WorldFileError(source + ": " + problem);
        }

        [[noreturn]] void failKey(const std::string &source, const std::string &key, const std::string &problem)
        {
            fail(source, "'" + key + "': " + problem);
        }

        enum class MapMode
        {
            Trinary,
            Scale,
            Raw
        };

        /// The YAML file's keys, checked.
        struct MapHeader
        {
            std::string image;
            double resolution = 0;
            Point2 origin;
            double yaw = 0;  ///< rad, the turn of the map's frame about the origin
            bool negate = false;
            double occupiedThreshold = 0, freeThreshold = 0;
            MapMode mode = MapMode::Trinary;
        };

        /// An image's pixels: value / maxValue is the shade from 0 (black) to 1 (white); opaque is 0 where the
        /// pixel is not fully opaque. Row 0 is the image's top.
        struct Pixels
        {
            int width = 0, height = 0;
            unsigned maxValue = 255;
            std::vector<std::uint16_t> value;
            std::vector<std::uint8_t> opaque;
        };

        std::string scalarText(const YAML::Node &node)
        {
            if (node.IsNull())
                return "an empty value";
            return node.IsScalar() ? "'" + node.Scalar() + "'" : "a list or mapping";
        }

        double number(const YAML::Node &node, const std::string &key, const std::string &source)
        {
            double value = 0;
            if (!node.IsScalar() || !YAML::convert<double>::decode(node, value))
                failKey(source, key, scalarText(node) + " is not a number");
            if (!std::isfinite(value))
                failKey(source, key, scalarText(node) + " is not a finite number");
            return value;
        }

        double threshold(const YAML::Node &node, const std::string &key, const std::string &source)
        {
            const double value = number(node, key, source);
            if (!(value >= 0.0 && value <= 1.0))
                failKey(source, key, scalarText(node) + " is not from 0 to 1");
            return value;
        }

        void readKey(MapHeader &header, const std::string &key, const YAML::Node &value, const std::string &source)
        {
            if (key == "image")
            {
                if (!value.IsScalar() || value.Scalar().empty())
                    failKey(source, key, "expected the image file's name");
                header.image = value.Scalar();
            }
            else if (key == "resolution")
            {
                header.resolution = number(value, key, source);
                if (!(header.resolution > 0))
                    failKey(source, key, scalarText(value) + " is not > 0 (metres per cell)");
            }
            else if (key == "origin")
            {
                if (!value.IsSequence() || value.size() != 3)
                    failKey(source, key, "expected [x, y, yaw]");
                header.origin = {number(value[0], key, source), number(value[1], key, source)};
                header.yaw = number(value[2], key, source);
            }
            else if (key == "negate")
            {
                const std::string text = value.IsScalar() ? value.Scalar() : "";
                if (text == "0" || text == "false")
                    header.negate = false;
                else if (text == "1" || text == "true")
                    header.negate = true;
                else
                    failKey(source, key, scalarText(value) + " is not 0 or 1");
            }
            else if (key == "occupied_thresh")
                header.occupiedThreshold = threshold(value, key, source);
            else if (key == "free_thresh")
                header.freeThreshold = threshold(value, key, source);
            else if (key == "mode")
            {
                const std::string text = value.IsScalar() ? value.Scalar() : "";
                if (text == "trinary")
                    header.mode = MapMode::Trinary;
                else if (text == "scale")
                    header.mode = MapMode::Scale;
                else if (text == "raw")
                    header.mode = MapMode::Raw;
                else
                    failKey(source, key, scalarText(value) + " is not trinary, scale or raw");
            }
            else
                // nav2's map_io reads the keys it knows and ignores the rest; so do we, but say so.
                OMPL_WARN("%s: unknown key '%s' ignored (known: image, resolution, origin, negate, occupied_thresh, "
                          "free_thresh, mode)",
                          source.c_str(), key.c_str());
        }

        MapHeader parseHeader(const std::string &yamlText, const std::string &source)
        {
            if (yamlText.size() > kMaxMapYamlBytes)
                fail(source, "a map's YAML file of " + std::to_string(yamlText.size()) + " bytes; at most " +
                                 std::to_string(kMaxMapYamlBytes));
            YAML::Node root;
            try
            {
                root = YAML::Load(yamlText);
            }
            catch (const YAML::Exception &e)
            {
                fail(source, "not valid YAML: " + e.msg +
                                 (e.mark.is_null() ? "" : " (line " + std::to_string(e.mark.line + 1) + ")"));
            }
            if (!root.IsMap())
                fail(source, "not a map file: expected the keys image, resolution, origin, occupied_thresh and "
                             "free_thresh");
            MapHeader header;
            std::set<std::string> seen;
            for (const auto &entry : root)
            {
                if (!entry.first.IsScalar())
                    fail(source, "a key that is not a name");
                const std::string key = entry.first.Scalar();
                if (!seen.insert(key).second)
                    fail(source, "'" + key + "' given twice");
                readKey(header, key, entry.second, source);
            }
            for (const char *required : {"image", "resolution", "origin", "occupied_thresh", "free_thresh"})
                if (!seen.count(required))
                    fail(source, std::string("missing key '") + required + "'");
            if (!(header.freeThreshold <= header.occupiedThreshold))
                fail(source, "'free_thresh' " + std::to_string(header.freeThreshold) + " exceeds 'occupied_thresh' " +
                                 std::to_string(header.occupiedThreshold));
            return header;
        }

        void requireSize(double width, double height, const std::string &source)
        {
            if (!(width >= 1 && height >= 1))
                fail(source, "the image has no pixels");
            if (width * height > static_cast<double>(OccupancyGrid::kMaxCells))
                fail(source, "an image of " + std::to_string(static_cast<long long>(width)) + " x " +
                                 std::to_string(static_cast<long long>(height)) + " pixels; a map has at most " +
                                 std::to_string(OccupancyGrid::kMaxCells) + " cells");
        }

        /// PGM (netpbm P2 and P5): the header's numbers separated by whitespace and "#" comments, one whitespace
        /// byte, then the samples (P5: 1 byte each, or 2 bytes big-endian for a maxval above 255).
        class PgmReader
        {
        public:
            PgmReader(const std::string &bytes, const std::string &source) : bytes_(bytes), source_(source)
            {
            }

            Pixels read()
            {
                const bool binary = bytes_[1] == '5';
                pos_ = 2;
                Pixels pixels;
                const unsigned long width = headerNumber("width"), height = headerNumber("height");
                requireSize(static_cast<double>(width), static_cast<double>(height), source_);
                pixels.width = static_cast<int>(width);
                pixels.height = static_cast<int>(height);
                const unsigned long maxValue = headerNumber("maxval");
                if (maxValue < 1 || maxValue > 65535)
                    fail(source_, "bad PGM header: maxval " + std::to_string(maxValue) + " is not from 1 to 65535");
                pixels.maxValue = static_cast<unsigned>(maxValue);
                if (pos_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[pos_])))
                    fail(source_, "bad PGM header: no whitespace after maxval");
                ++pos_;
                const std::size_t count = width * height;
                if (binary)
                    readBinary(pixels, count);
                else
                    readText(pixels, count);
                pixels.opaque.assign(count, 1);
                return pixels;
            }

        private:
            void skipSpaceAndComments()
            {
                while (pos_ < bytes_.size())
                {
                    const char c = bytes_[pos_];
                    if (c == '#')
                        while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r')
                            ++pos_;
                    else if (std::isspace(static_cast<unsigned char>(c)))
                        ++pos_;
                    else
                        return;
                }
            }

            /// A decimal number of at most 9 digits (a header that long is not a map's).
            unsigned long headerNumber(const char *what)
            {
                skipSpaceAndComments();
                unsigned long value = 0;
                int digits = 0;
                while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_])))
                {
                    if (++digits > 9)
                        fail(source_, std::string("bad PGM header: the ") + what + " has more than 9 digits");
                    value = value * 10 + static_cast<unsigned long>(bytes_[pos_++] - '0');
                }
                if (digits == 0)
                    fail(source_, std::string("bad PGM header: no ") + what);
                return value;
            }

            void readBinary(Pixels &pixels, std::size_t count)
            {
                const std::size_t sampleBytes = pixels.maxValue > 255 ? 2 : 1;
                const std::size_t available = bytes_.size() - pos_;
                if (available / sampleBytes < count)
                    fail(source_, "truncated PGM data: " + std::to_string(available) + " of " +
                                      std::to_string(count * sampleBytes) + " bytes");
                pixels.value.resize(count);
                const auto *data = reinterpret_cast<const unsigned char *>(bytes_.data() + pos_);
                for (std::size_t k = 0; k < count; ++k)
                {
                    const unsigned v = sampleBytes == 2 ? (data[2 * k] << 8u) | data[2 * k + 1] : data[k];
                    if (v > pixels.maxValue)
                        fail(source_, "PGM sample " + std::to_string(k) + " is " + std::to_string(v) +
                                          ", above maxval " + std::to_string(pixels.maxValue));
                    pixels.value[k] = static_cast<std::uint16_t>(v);
                }
            }

            void readText(Pixels &pixels, std::size_t count)
            {
                // Each sample takes a digit and a separator, so a short file is refused before any allocation.
                if ((bytes_.size() - pos_ + 1) / 2 < count)
                    fail(source_, "truncated PGM data: too few bytes for " + std::to_string(count) + " samples");
                pixels.value.resize(count);
                for (std::size_t k = 0; k < count; ++k)
                {
                    skipSpaceAndComments();
                    if (pos_ >= bytes_.size())
                        fail(source_, "truncated PGM data: " + std::to_string(k) + " of " + std::to_string(count) +
                                          " samples");
                    const unsigned long v = headerNumber("sample");
                    if (v > pixels.maxValue)
                        fail(source_, "PGM sample " + std::to_string(k) + " is " + std::to_string(v) +
                                          ", above maxval " + std::to_string(pixels.maxValue));
                    pixels.value[k] = static_cast<std::uint16_t>(v);
                }
            }

            const std::string &bytes_;
            const std::string &source_;
            std::size_t pos_ = 0;
        };

        /// PNG through libpng's simplified API (no longjmp), as RGBA: 8 bits per channel, or 16 bits (linear,
        /// alpha premultiplied, undone here) for a 16-bit file. The shade is the mean of red, green and blue.
        Pixels readPng(const std::string &bytes, const std::string &source)
        {
            png_image image;
            std::memset(&image, 0, sizeof image);
            image.version = PNG_IMAGE_VERSION;
            const auto cleanup = [&]() { png_image_free(&image); };
            if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()))
            {
                const std::string message = image.message;
                cleanup();
                fail(source, "bad PNG: " + message);
            }
            if (!(image.width >= 1 && image.height >= 1) ||
                static_cast<double>(image.width) * image.height > static_cast<double>(OccupancyGrid::kMaxCells))
            {
                cleanup();
                requireSize(image.width, image.height, source);
            }
            const bool sixteen = (image.format & PNG_FORMAT_FLAG_LINEAR) != 0;
            image.format = sixteen ? PNG_FORMAT_LINEAR_RGB_ALPHA : PNG_FORMAT_RGBA;
            Pixels pixels;
            pixels.width = static_cast<int>(image.width);
            pixels.height = static_cast<int>(image.height);
            pixels.maxValue = sixteen ? 65535 : 255;
            const std::size_t count = static_cast<std::size_t>(image.width) * image.height;
            std::vector<std::uint8_t> buffer(PNG_IMAGE_SIZE(image));
            if (!png_image_finish_read(&image, nullptr, buffer.data(), 0, nullptr))
            {
                const std::string message = image.message;
                cleanup();
                fail(source, "bad PNG data: " + message);
            }
            cleanup();
            pixels.value.resize(count);
            pixels.opaque.resize(count);
            for (std::size_t k = 0; k < count; ++k)
            {
                double red, green, blue, alpha;
                if (sixteen)
                {
                    std::uint16_t channel[4];
                    std::memcpy(channel, &buffer[8 * k], sizeof channel);
                    alpha = channel[3];
                    const double unpremultiply = alpha > 0 ? 65535.0 / alpha : 0.0;
                    red = channel[0] * unpremultiply;
                    green = channel[1] * unpremultiply;
                    blue = channel[2] * unpremultiply;
                }
                else
                {
                    red = buffer[4 * k];
                    green = buffer[4 * k + 1];
                    blue = buffer[4 * k + 2];
                    alpha = buffer[4 * k + 3];
                }
                const double mean = std::min<double>(pixels.maxValue, (red + green + blue) / 3.0);
                pixels.value[k] = static_cast<std::uint16_t>(std::lround(mean));
                pixels.opaque[k] = alpha >= pixels.maxValue ? 1 : 0;
            }
            return pixels;
        }

        Pixels readImage(const std::string &bytes, const std::string &source)
        {
            if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '2' || bytes[1] == '5'))
                return PgmReader(bytes, source).read();
            if (bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0)
                return readPng(bytes, source);
            fail(source, "not a PGM (P2, P5) or PNG image");
        }

        /// A pixel's cell, as nav2's map_io reads it: the occupancy p = 1 - shade (shade with `negate`) is
        /// occupied above occupied_thresh and free below free_thresh. Scale mode also makes a transparent pixel
        /// unknown; raw mode reads the value (0 .. 255) as a percentage, unknown above 100, without negate. What
        /// lies between the thresholds is unknown: a planner has no use for a probability.
        CellState classify(const MapHeader &header, unsigned value, unsigned maxValue, bool opaque)
        {
            // Quotients as map_io computes them, so that a value on a threshold falls on the same side.
            const double shade = static_cast<double>(value) / maxValue;
            double occupancy = header.negate ? shade : static_cast<double>(maxValue - value) / maxValue;
            if (header.mode == MapMode::Scale && !opaque)
                return CellState::Unknown;
            if (header.mode == MapMode::Raw)
            {
                const double percent = std::round(shade * 255.0);
                if (percent > 100.0)
                    return CellState::Unknown;
                occupancy = percent / 100.0;
            }
            if (occupancy > header.occupiedThreshold)
                return CellState::Occupied;
            if (occupancy < header.freeThreshold)
                return CellState::Free;
            return CellState::Unknown;
        }

        std::string readFile(const std::string &path, std::size_t maxBytes, const std::string &source,
                             const std::string &what)
        {
            std::error_code error;
            if (std::filesystem::is_directory(path, error))
                fail(source, what + " '" + path + "' is a directory");
            std::ifstream file(path, std::ios::binary);
            if (!file)
                fail(source, "cannot open " + what + " '" + path + "'");
            std::string bytes;
            char chunk[65536];
            while (file.read(chunk, sizeof chunk) || file.gcount() > 0)
            {
                bytes.append(chunk, static_cast<std::size_t>(file.gcount()));
                if (bytes.size() > maxBytes)
                    fail(source, what + " '" + path + "' is larger than " + std::to_string(maxBytes) + " bytes");
            }
            return bytes;
        }

        OccupancyGrid makeGrid(const MapHeader &header, const Pixels &pixels, const OccupancyMapOptions &options,
                               const std::string &source)
        {
            const double side = std::max(pixels.width, pixels.height) * header.resolution;
            if (!(side <= kMaxWorldSide))
                failKey(source, "resolution", "the map would be " + std::to_string(side) + " m long; at most " +
                                                  std::to_string(kMaxWorldSide) + " m a side");
            std::vector<CellState> cells(pixels.value.size());
            for (int row = 0; row < pixels.height; ++row)
            {
                const int j = pixels.height - 1 - row;  // image row 0 is the map's top
                for (int i = 0; i < pixels.width; ++i)
                {
                    const std::size_t k = static_cast<std::size_t>(row) * pixels.width + i;
                    cells[static_cast<std::size_t>(j) * pixels.width + i] =
                        classify(header, pixels.value[k], pixels.maxValue, pixels.opaque[k] != 0);
                }
            }
            try
            {
                return OccupancyGrid(pixels.width, pixels.height, header.resolution, header.origin, std::move(cells),
                                     options.unknownIsFree, header.yaw);
            }
            catch (const std::invalid_argument &e)
            {
                fail(source, e.what());
            }
        }
    }  // namespace

    OccupancyGrid parseOccupancyMap(const std::string &yamlText, const std::string &imageBytes,
                                    const std::string &source, const OccupancyMapOptions &options,
                                    const std::string &imageSource)
    {
        const MapHeader header = parseHeader(yamlText, source);
        return makeGrid(header, readImage(imageBytes, imageSource), options, source);
    }

    OccupancyGrid loadOccupancyMap(const std::string &yamlPath, const OccupancyMapOptions &options)
    {
        const std::string yamlText = readFile(yamlPath, kMaxMapYamlBytes, yamlPath, "map file");
        const MapHeader header = parseHeader(yamlText, yamlPath);
        const std::filesystem::path image(header.image);
        const std::string imagePath =
            image.is_absolute() ? image.string() : (std::filesystem::path(yamlPath).parent_path() / image).string();
        const std::string imageBytes = readFile(imagePath, kMaxMapImageBytes, yamlPath + ": 'image'", "image file");
        return makeGrid(header, readImage(imageBytes, imagePath), options, yamlPath);
    }

    World loadMapWorld(const std::string &yamlPath, const OccupancyMapOptions &options)
    {
        const OccupancyGrid grid = loadOccupancyMap(yamlPath, options);
        const std::string stem = std::filesystem::path(yamlPath).stem().string();
        World world = gridWorld(grid, stem.empty() ? "map" : stem);
        return world;
    }
}  // namespace ompl_dirt
