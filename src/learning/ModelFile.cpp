#include "ompl_dirt/learning/ModelFile.h"

#include "BinaryIo.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>

namespace ompl_dirt
{
    namespace
    {
        constexpr const char *kMagic = "ompl_dirt_model";
        constexpr const char *kEndHeader = "end_header";
        /// A header longer than this is not a model file (real headers are about 2 KB).
        constexpr std::size_t kMaxHeaderBytes = 1 << 20;
        /// Sanity bounds that keep a corrupt header from asking for absurd allocations.
        constexpr std::uint32_t kMaxWidth = 1 << 14;
        constexpr std::uint32_t kMaxSetSize = 64;
        constexpr std::uint32_t kMaxStateFeatures = 1 << 12;

        std::string shapeText(const std::vector<std::uint32_t> &shape)
        {
            std::string out = "[";
            for (std::size_t i = 0; i < shape.size(); ++i)
                out += (i == 0 ? "" : " x ") + std::to_string(shape[i]);
            return out + "]";
        }

        using binary_io::shortestDecimal;

        bool isStandardDeviation(const std::string &tensorName)
        {
            return tensorName == "input.state_std" || tensorName == "input.map_std" || tensorName == "output.std";
        }

        void requireRange(const char *field, std::uint64_t value, std::uint64_t lo, std::uint64_t hi)
        {
            if (value < lo || value > hi)
                throw std::invalid_argument(std::string(field) + " is " + std::to_string(value) + ", must be in [" +
                                            std::to_string(lo) + ", " + std::to_string(hi) + "]");
        }

        void requirePositiveFinite(const char *field, double value)
        {
            if (!(std::isfinite(value) && value > 0))
                throw std::invalid_argument(std::string(field) + " is " + shortestDecimal(value) +
                                            ", must be finite and > 0");
        }
    }  // namespace

    std::string architectureName(NetworkArchitecture architecture)
    {
        return architecture == NetworkArchitecture::FC ? "FC" : "Conv";
    }

    std::size_t TensorSpec::size() const
    {
        std::size_t n = 1;
        for (std::uint32_t d : shape)
            n *= d;
        return n;
    }

    void ModelConfig::validate() const
    {
        requireRange("map_size", maps.size, 1, 256);
        requirePositiveFinite("map_resolution", maps.resolution);
        if (!(maps.forwardOffset >= 0.0 && maps.forwardOffset <= 0.5 * maps.size * maps.resolution))
            throw std::invalid_argument("map_forward_offset " + shortestDecimal(maps.forwardOffset) +
                                        " is not from 0 to half the window");
        requirePositiveFinite("heuristic_cap", maps.heuristicCap);
        if (maps.heuristicCap > 1e6)
            throw std::invalid_argument("heuristic_cap is " + shortestDecimal(maps.heuristicCap) + ", must be <= 1e6");
        requireRange("state_features", stateFeatures, 1, kMaxStateFeatures);
        requireRange("set_size", setSize, 1, kMaxSetSize);
        requireRange("min_steps", minSteps, 1, std::numeric_limits<std::uint32_t>::max());
        requireRange("max_steps", maxSteps, minSteps, std::numeric_limits<std::uint32_t>::max());
        requirePositiveFinite("propagation_step", propagationStep);
        requirePositiveFinite("max_acceleration", maxAcceleration);
        requireRange("state_encoder_width", stateEncoderWidth, 1, kMaxWidth);
        requireRange("map_encoder_width", mapEncoderWidth, 1, kMaxWidth);
        requireRange("head_hidden", headHidden, 1, kMaxWidth);
        if (architecture == NetworkArchitecture::Conv)
        {
            requireRange("conv_channels (first)", convChannels1, 1, 1024);
            requireRange("conv_channels (second)", convChannels2, 1, 1024);
        }
    }

    std::uint32_t ModelConfig::convSide(int layer) const
    {
        std::uint32_t side = maps.size;
        for (int l = 0; l < layer; ++l)
            side = (side - 1) / 2 + 1;
        return side;
    }

    std::uint32_t ModelConfig::headInputs(std::uint32_t k) const
    {
        return k == 0 ? stateEncoderWidth + 2 * mapEncoderWidth : stateEncoderWidth + mapEncoderWidth + 3 * k;
    }

    std::vector<TensorSpec> ModelConfig::tensorSpecs() const
    {
        std::vector<TensorSpec> specs = {
            {"input.state_mean", {stateFeatures}},
            {"input.state_std", {stateFeatures}},
            {"input.map_mean", {2}},
            {"input.map_std", {2}},
            {"output.mean", {setSize, 3}},
            {"output.std", {setSize, 3}},
            {"state.weight", {stateEncoderWidth, stateFeatures}},
            {"state.bias", {stateEncoderWidth}},
        };
        for (const std::string map : {"occupancy", "heuristic"})
        {
            if (architecture == NetworkArchitecture::FC)
            {
                specs.push_back({map + ".weight", {mapEncoderWidth, mapCells()}});
                specs.push_back({map + ".bias", {mapEncoderWidth}});
            }
            else
            {
                const std::uint32_t side2 = convSide(2);
                specs.push_back({map + ".conv1.weight", {convChannels1, 1, 3, 3}});
                specs.push_back({map + ".conv1.bias", {convChannels1}});
                specs.push_back({map + ".conv2.weight", {convChannels2, convChannels1, 3, 3}});
                specs.push_back({map + ".conv2.bias", {convChannels2}});
                specs.push_back({map + ".linear.weight", {mapEncoderWidth, convChannels2 * side2 * side2}});
                specs.push_back({map + ".linear.bias", {mapEncoderWidth}});
            }
        }
        for (std::uint32_t k = 0; k < setSize; ++k)
        {
            const std::string head = "head" + std::to_string(k);
            specs.push_back({head + ".hidden.weight", {headHidden, headInputs(k)}});
            specs.push_back({head + ".hidden.bias", {headHidden}});
            specs.push_back({head + ".output.weight", {3, headHidden}});
            specs.push_back({head + ".output.bias", {3}});
        }
        return specs;
    }

    std::size_t ModelConfig::parameterCount() const
    {
        std::size_t n = 0;
        for (const TensorSpec &spec : tensorSpecs())
            if (spec.name.compare(0, 6, "input.") != 0 && spec.name.compare(0, 7, "output.") != 0)
                n += spec.size();
        return n;
    }

    ManeuverNetworkModel::ManeuverNetworkModel(const ModelConfig &c) : config(c)
    {
        config.validate();
        for (const TensorSpec &spec : config.tensorSpecs())
        {
            tensors.emplace_back(spec.size(), isStandardDeviation(spec.name) ? 1.0f : 0.0f);
        }
    }

    const std::vector<float> &ManeuverNetworkModel::tensor(const std::string &name) const
    {
        const std::vector<TensorSpec> specs = config.tensorSpecs();
        for (std::size_t i = 0; i < specs.size() && i < tensors.size(); ++i)
            if (specs[i].name == name)
                return tensors[i];
        throw std::out_of_range("model has no tensor '" + name + "'");
    }

    std::vector<float> &ManeuverNetworkModel::tensor(const std::string &name)
    {
        return const_cast<std::vector<float> &>(static_cast<const ManeuverNetworkModel &>(*this).tensor(name));
    }

    void ManeuverNetworkModel::validate() const
    {
        config.validate();
        const std::vector<TensorSpec> specs = config.tensorSpecs();
        if (tensors.size() != specs.size())
            throw std::invalid_argument("has " + std::to_string(tensors.size()) + " tensors, the " +
                                        architectureName(config.architecture) + " architecture needs " +
                                        std::to_string(specs.size()));
        for (std::size_t i = 0; i < specs.size(); ++i)
        {
            const TensorSpec &spec = specs[i];
            if (tensors[i].size() != spec.size())
                throw std::invalid_argument("tensor '" + spec.name + "' has " + std::to_string(tensors[i].size()) +
                                            " values, its shape " + shapeText(spec.shape) + " needs " +
                                            std::to_string(spec.size()));
            const bool positive = isStandardDeviation(spec.name);
            for (std::size_t j = 0; j < tensors[i].size(); ++j)
            {
                const float v = tensors[i][j];
                if (!std::isfinite(v))
                    throw std::invalid_argument("tensor '" + spec.name + "' value " + std::to_string(j) + " is " +
                                                (std::isnan(v) ? "NaN" : "infinite"));
                if (positive && !(v > 0))
                    throw std::invalid_argument("tensor '" + spec.name + "' value " + std::to_string(j) + " is " +
                                                std::to_string(v) + ", a standard deviation must be > 0");
            }
        }
        for (const std::string &c : comments)
            if (c.find_first_of("\r\n") != std::string::npos)
                throw std::invalid_argument("a comment contains a line break");
    }

    std::string serializeModel(const ManeuverNetworkModel &model)
    {
        model.validate();
        const ModelConfig &c = model.config;
        std::ostringstream h;
        h << kMagic << '\n';
        h << "format_version " << ManeuverNetworkModel::kFormatVersion << '\n';
        for (const std::string &comment : model.comments)
            h << "# " << comment << '\n';
        h << "architecture " << (c.architecture == NetworkArchitecture::FC ? "fc" : "conv") << '\n';
        h << "state_features " << c.stateFeatures << '\n';
        h << "set_size " << c.setSize << '\n';
        h << "map_size " << c.maps.size << '\n';
        h << "map_resolution " << shortestDecimal(c.maps.resolution) << '\n';
        h << "map_frame " << (c.maps.robotFrame ? "robot" : "world") << '\n';
        h << "map_forward_offset " << shortestDecimal(c.maps.forwardOffset) << '\n';
        h << "heuristic_cap " << shortestDecimal(c.maps.heuristicCap) << '\n';
        h << "min_steps " << c.minSteps << '\n';
        h << "max_steps " << c.maxSteps << '\n';
        h << "propagation_step " << shortestDecimal(c.propagationStep) << '\n';
        h << "max_acceleration " << shortestDecimal(c.maxAcceleration) << '\n';
        h << "state_encoder_width " << c.stateEncoderWidth << '\n';
        h << "map_encoder_width " << c.mapEncoderWidth << '\n';
        h << "head_hidden " << c.headHidden << '\n';
        if (c.architecture == NetworkArchitecture::Conv)
            h << "conv_channels " << c.convChannels1 << ' ' << c.convChannels2 << '\n';
        const std::vector<TensorSpec> specs = c.tensorSpecs();
        for (const TensorSpec &spec : specs)
        {
            h << "tensor " << spec.name;
            for (std::uint32_t d : spec.shape)
                h << ' ' << d;
            h << '\n';
        }
        h << kEndHeader << '\n';

        std::string out = h.str();
        for (const std::vector<float> &t : model.tensors)
            for (float v : t)
            {
                unsigned char bytes[4];
                binary_io::putF32(bytes, v);
                out.append(reinterpret_cast<const char *>(bytes), 4);
            }
        return out;
    }

    namespace
    {
        /// Reports a problem of the model file `source`: every problem is one ModelFileError line.
        class HeaderParser
        {
        public:
            explicit HeaderParser(const std::string &source) : source_(source)
            {
            }

            [[noreturn]] void fail(const std::string &problem) const
            {
                throw ModelFileError(source_ + ": " + problem);
            }

            std::uint32_t unsignedValue(const std::string &key, const std::string &text) const
            {
                if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 10)
                    fail(key + " '" + text + "' is not an unsigned integer");
                const unsigned long long v = std::stoull(text);
                if (v > std::numeric_limits<std::uint32_t>::max())
                    fail(key + " " + text + " is too large");
                return static_cast<std::uint32_t>(v);
            }

            double doubleValue(const std::string &key, const std::string &text) const
            {
                char *end = nullptr;
                const double v = std::strtod(text.c_str(), &end);
                if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
                    fail(key + " '" + text + "' is not a finite number");
                return v;
            }

        private:
            const std::string &source_;
        };

        std::vector<std::string> splitWords(const std::string &line)
        {
            std::vector<std::string> words;
            std::istringstream in(line);
            std::string w;
            while (in >> w)
                words.push_back(w);
            return words;
        }

        /// The text header of a model file sorted into its parts, before any value is interpreted.
        struct HeaderSections
        {
            std::vector<std::string> comments;                       ///< '#' lines, without "# "
            std::map<std::string, std::vector<std::string>> values;  ///< "key value..." lines
            std::vector<TensorSpec> declared;                        ///< "tensor name shape..." lines, in order
        };

        /// Checks the magic line and finds the end of the header. Returns the header lines after the magic
        /// line; `dataStart` receives the offset of the tensor data.
        std::vector<std::string> headerLines(const std::string &bytes, const HeaderParser &p, std::size_t &dataStart)
        {
            const std::string magicLine = std::string(kMagic) + "\n";
            if (bytes.compare(0, magicLine.size(), magicLine) != 0)
                p.fail("not an ompl_dirt model file (bad magic: expected a first line '" + std::string(kMagic) + "')");
            const std::string endLine = "\n" + std::string(kEndHeader) + "\n";
            const std::size_t endPos = bytes.find(endLine);
            if (endPos == std::string::npos || endPos > kMaxHeaderBytes)
                p.fail("no '" + std::string(kEndHeader) + "' line: the header is truncated or the file is corrupt");
            dataStart = endPos + endLine.size();
            std::vector<std::string> lines;
            std::istringstream in(bytes.substr(magicLine.size(), endPos + 1 - magicLine.size()));
            std::string line;
            while (std::getline(in, line))
                lines.push_back(line);
            return lines;
        }

        /// The first header line must be "format_version <n>" with a version this build reads (1 or 2); returns it.
        std::uint32_t checkFormatVersion(const std::vector<std::string> &lines, const HeaderParser &p)
        {
            if (lines.empty() || lines[0].compare(0, 15, "format_version ") != 0)
                p.fail("the second line must be 'format_version <n>'");
            const std::uint32_t version = p.unsignedValue("format_version", lines[0].substr(15));
            if (version != 1 && version != ManeuverNetworkModel::kFormatVersion)
                p.fail("unsupported model format version " + std::to_string(version) +
                       " (this build reads versions 1 and " + std::to_string(ManeuverNetworkModel::kFormatVersion) +
                       ")");
            return version;
        }

        /// Sorts the lines after the version into comments, keys (each once, all before the tensor list) and
        /// tensor declarations. Line numbers in messages count the magic line as 1.
        HeaderSections splitHeader(const std::vector<std::string> &lines, const HeaderParser &p)
        {
            HeaderSections h;
            for (std::size_t i = 1; i < lines.size(); ++i)
            {
                const std::string &line = lines[i];
                if (!line.empty() && line[0] == '#')
                {
                    h.comments.push_back(line.size() > 2 && line[1] == ' ' ? line.substr(2) : line.substr(1));
                    continue;
                }
                std::vector<std::string> words = splitWords(line);
                if (words.empty())
                    continue;
                const std::string key = words[0];
                words.erase(words.begin());
                if (key == "tensor")
                {
                    if (words.empty())
                        p.fail("header line " + std::to_string(i + 2) + ": 'tensor' needs a name and a shape");
                    TensorSpec spec{words[0], {}};
                    for (std::size_t w = 1; w < words.size(); ++w)
                        spec.shape.push_back(p.unsignedValue("tensor " + spec.name + " dimension", words[w]));
                    h.declared.push_back(spec);
                    continue;
                }
                if (!h.declared.empty())
                    p.fail("header line " + std::to_string(i + 2) + ": key '" + key + "' after the tensor list");
                if (h.values.count(key) != 0)
                    p.fail("header key '" + key + "' appears twice");
                h.values[key] = words;
            }
            return h;
        }

        /// Hands out the values of the header keys, each once; what is left at the end is an unknown key.
        class KeyReader
        {
        public:
            KeyReader(std::map<std::string, std::vector<std::string>> values, const HeaderParser &p)
                : values_(std::move(values)), p_(p)
            {
            }

            /// The `count` values of `key`, which must be present.
            std::vector<std::string> take(const std::string &key, std::size_t count)
            {
                const auto it = values_.find(key);
                if (it == values_.end())
                    p_.fail("missing header key '" + key + "'");
                if (it->second.size() != count)
                    p_.fail("header key '" + key + "' needs " + std::to_string(count) + " value" +
                            (count == 1 ? "" : "s") + ", has " + std::to_string(it->second.size()));
                std::vector<std::string> out = it->second;
                values_.erase(it);
                return out;
            }
            std::string word(const std::string &key)
            {
                return take(key, 1)[0];
            }
            std::uint32_t unsignedValue(const std::string &key)
            {
                return p_.unsignedValue(key, word(key));
            }
            double doubleValue(const std::string &key)
            {
                return p_.doubleValue(key, word(key));
            }
            /// Fails naming the first key no one took.
            void requireAllTaken() const
            {
                if (values_.empty())
                    return;
                const std::string &key = values_.begin()->first;
                p_.fail("unknown header key '" + key + "'" +
                        (key == "conv_channels" ? " (only conv models have conv channels)" : ""));
            }

        private:
            std::map<std::string, std::vector<std::string>> values_;
            const HeaderParser &p_;
        };

        /// The configuration keys, each checked, then the configuration as a whole (ModelConfig::validate()).
        /// Format 1 has no map_forward_offset and heuristic_cap keys: its window is centred on the robot and its
        /// heuristic feature capped at 20 s (LocalMapParameters' defaults).
        ModelConfig parseConfig(KeyReader keys, const HeaderParser &p, std::uint32_t version)
        {
            ModelConfig c;
            const std::string arch = keys.word("architecture");
            if (arch == "fc")
                c.architecture = NetworkArchitecture::FC;
            else if (arch == "conv")
                c.architecture = NetworkArchitecture::Conv;
            else
                p.fail("architecture '" + arch + "' is not 'fc' or 'conv'");
            c.stateFeatures = keys.unsignedValue("state_features");
            c.setSize = keys.unsignedValue("set_size");
            c.maps.size = keys.unsignedValue("map_size");
            c.maps.resolution = keys.doubleValue("map_resolution");
            const std::string frame = keys.word("map_frame");
            if (frame != "robot" && frame != "world")
                p.fail("map_frame '" + frame + "' is not 'robot' or 'world'");
            c.maps.robotFrame = frame == "robot";
            c.maps.forwardOffset = version >= 2 ? keys.doubleValue("map_forward_offset") : kFormat1ForwardOffset;
            c.maps.heuristicCap = version >= 2 ? keys.doubleValue("heuristic_cap") : kFormat1HeuristicCap;
            c.minSteps = keys.unsignedValue("min_steps");
            c.maxSteps = keys.unsignedValue("max_steps");
            c.propagationStep = keys.doubleValue("propagation_step");
            c.maxAcceleration = keys.doubleValue("max_acceleration");
            c.stateEncoderWidth = keys.unsignedValue("state_encoder_width");
            c.mapEncoderWidth = keys.unsignedValue("map_encoder_width");
            c.headHidden = keys.unsignedValue("head_hidden");
            if (c.architecture == NetworkArchitecture::Conv)
            {
                const std::vector<std::string> channels = keys.take("conv_channels", 2);
                c.convChannels1 = p.unsignedValue("conv_channels", channels[0]);
                c.convChannels2 = p.unsignedValue("conv_channels", channels[1]);
            }
            keys.requireAllTaken();
            try
            {
                c.validate();
            }
            catch (const std::invalid_argument &e)
            {
                p.fail(e.what());
            }
            return c;
        }

        /// The declared tensors must be exactly those the configuration needs, in order. Returns the number of
        /// values they hold.
        std::size_t checkTensorShapes(const std::vector<TensorSpec> &declared, const ModelConfig &c,
                                      const HeaderParser &p)
        {
            const std::vector<TensorSpec> specs = c.tensorSpecs();
            if (declared.size() != specs.size())
                p.fail("shape mismatch: the header declares " + std::to_string(declared.size()) + " tensors, a " +
                       (c.architecture == NetworkArchitecture::FC ? "fc" : "conv") + " model with set_size " +
                       std::to_string(c.setSize) + " has " + std::to_string(specs.size()));
            std::size_t total = 0;
            for (std::size_t i = 0; i < specs.size(); ++i)
            {
                if (declared[i].name != specs[i].name)
                    p.fail("tensor " + std::to_string(i) + " is '" + declared[i].name + "', expected '" +
                           specs[i].name + "'");
                if (declared[i].shape != specs[i].shape)
                    p.fail("shape mismatch: tensor '" + specs[i].name + "' is " + shapeText(declared[i].shape) +
                           ", the header's architecture needs " + shapeText(specs[i].shape));
                total += specs[i].size();
            }
            return total;
        }

        /// The little-endian float32 tensors after the header: exactly `values` of them, nothing after.
        std::vector<std::vector<float>> readTensors(const std::string &bytes, std::size_t dataStart,
                                                    const std::vector<TensorSpec> &specs, std::size_t values,
                                                    const HeaderParser &p)
        {
            const std::size_t available = bytes.size() - dataStart, needed = values * 4;
            if (available < needed)
                p.fail("truncated: " + std::to_string(available) + " bytes of tensor data, the header needs " +
                       std::to_string(needed));
            if (available > needed)
                p.fail(std::to_string(available - needed) + " unexpected bytes after the tensor data");
            const auto *in = reinterpret_cast<const unsigned char *>(bytes.data()) + dataStart;
            std::vector<std::vector<float>> tensors;
            for (const TensorSpec &spec : specs)
            {
                std::vector<float> t(spec.size());
                for (float &v : t)
                {
                    v = binary_io::getF32(in);
                    in += 4;
                }
                tensors.push_back(std::move(t));
            }
            return tensors;
        }
    }  // namespace

    ManeuverNetworkModel parseModel(const std::string &bytes, const std::string &source)
    {
        const HeaderParser p(source);
        std::size_t dataStart = 0;
        const std::vector<std::string> lines = headerLines(bytes, p, dataStart);
        const std::uint32_t version = checkFormatVersion(lines, p);
        HeaderSections header = splitHeader(lines, p);

        ManeuverNetworkModel model;
        model.comments = std::move(header.comments);
        model.config = parseConfig(KeyReader(std::move(header.values), p), p, version);
        const std::size_t values = checkTensorShapes(header.declared, model.config, p);
        model.tensors = readTensors(bytes, dataStart, model.config.tensorSpecs(), values, p);
        try
        {
            model.validate();
        }
        catch (const std::invalid_argument &e)
        {
            p.fail(e.what());
        }
        return model;
    }

    void saveModelFile(const std::string &path, const ManeuverNetworkModel &model)
    {
        std::string bytes;
        try
        {
            bytes = serializeModel(model);
        }
        catch (const std::invalid_argument &e)
        {
            throw ModelFileError(path + ": cannot save an invalid model: " + e.what());
        }
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        if (!out)
            throw ModelFileError(path + ": cannot open for writing");
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.close();
        if (!out)
            throw ModelFileError(path + ": write failed");
    }

    ManeuverNetworkModel loadModelFile(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw ModelFileError(path + ": cannot open the model file");
        std::ostringstream content;
        content << in.rdbuf();
        if (in.bad())
            throw ModelFileError(path + ": read failed");
        return parseModel(content.str(), path);
    }

    ManeuverNetworkModel randomModel(const ModelConfig &config, std::uint32_t seed)
    {
        ManeuverNetworkModel model(config);
        std::mt19937 rng(seed);
        // A platform-independent uniform in [lo, hi) (std distributions differ between libraries).
        auto uniform = [&rng](float lo, float hi) {
            return lo + (hi - lo) * static_cast<float>(rng() >> 8) * (1.0f / 16777216.0f);
        };
        const std::vector<TensorSpec> specs = model.config.tensorSpecs();
        for (std::size_t i = 0; i < specs.size(); ++i)
        {
            const TensorSpec &spec = specs[i];
            std::vector<float> &t = model.tensors[i];
            const bool isWeight = spec.name.size() > 7 && spec.name.compare(spec.name.size() - 7, 7, ".weight") == 0;
            const bool isBias = spec.name.size() > 5 && spec.name.compare(spec.name.size() - 5, 5, ".bias") == 0;
            if (isWeight || isBias)
            {
                // fan_in of a weight [out, in...] is the product of the inner dimensions; a bias shares its
                // weight's (the tensor before it).
                const TensorSpec &w = isWeight ? spec : specs[i - 1];
                const float bound = 1.0f / std::sqrt(static_cast<float>(w.size() / w.shape[0]));
                for (float &v : t)
                    v = uniform(-bound, bound);
            }
            else if (spec.name == "input.state_mean" || spec.name == "input.map_mean")
                for (float &v : t)
                    v = uniform(-0.5f, 0.5f);
            else if (spec.name == "input.state_std" || spec.name == "input.map_std")
                for (float &v : t)
                    v = uniform(0.5f, 2.0f);
            else if (spec.name == "output.mean")
                for (std::size_t j = 0; j < t.size(); ++j)
                    t[j] = j % 3 == 2 ? uniform(0.3f, 0.7f) : uniform(-0.2f, 0.2f);
            else if (spec.name == "output.std")
                for (float &v : t)
                    v = uniform(0.2f, 0.5f);
        }
        return model;
    }
}  // namespace ompl_dirt
