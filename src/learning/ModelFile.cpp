#include "ompl_dirt/learning/ModelFile.h"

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

        /// The shortest decimal text that reads back as exactly `value` (0.1 rather than 0.10000000000000001).
        std::string exactDouble(double value)
        {
            char buffer[64];
            for (int digits = 15; digits <= 17; ++digits)
            {
                std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
                if (std::strtod(buffer, nullptr) == value)
                    break;
            }
            return buffer;
        }

        bool littleEndianHost()
        {
            const std::uint32_t one = 1;
            unsigned char first;
            std::memcpy(&first, &one, 1);
            return first == 1;
        }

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
                throw std::invalid_argument(std::string(field) + " is " + exactDouble(value) +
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
        h << "map_resolution " << exactDouble(c.maps.resolution) << '\n';
        h << "map_frame " << (c.maps.robotFrame ? "robot" : "world") << '\n';
        h << "min_steps " << c.minSteps << '\n';
        h << "max_steps " << c.maxSteps << '\n';
        h << "propagation_step " << exactDouble(c.propagationStep) << '\n';
        h << "max_acceleration " << exactDouble(c.maxAcceleration) << '\n';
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
        const bool swap = !littleEndianHost();
        for (const std::vector<float> &t : model.tensors)
            for (float v : t)
            {
                char bytes[4];
                std::memcpy(bytes, &v, 4);
                if (swap)
                {
                    std::swap(bytes[0], bytes[3]);
                    std::swap(bytes[1], bytes[2]);
                }
                out.append(bytes, 4);
            }
        return out;
    }

    namespace
    {
        /// Parses the header lines of a model; every problem is one ModelFileError line.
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
    }  // namespace

    ManeuverNetworkModel parseModel(const std::string &bytes, const std::string &source)
    {
        HeaderParser p(source);
        const std::string magicLine = std::string(kMagic) + "\n";
        if (bytes.compare(0, magicLine.size(), magicLine) != 0)
            p.fail("not an ompl_dirt model file (bad magic: expected a first line '" + std::string(kMagic) + "')");
        const std::string endLine = "\n" + std::string(kEndHeader) + "\n";
        const std::size_t endPos = bytes.find(endLine);
        if (endPos == std::string::npos || endPos > kMaxHeaderBytes)
            p.fail("no '" + std::string(kEndHeader) + "' line: the header is truncated or the file is corrupt");
        const std::size_t dataStart = endPos + endLine.size();

        // Header lines: "key value...", '#' comments.
        std::vector<std::string> lines;
        {
            std::istringstream in(bytes.substr(magicLine.size(), endPos + 1 - magicLine.size()));
            std::string line;
            while (std::getline(in, line))
                lines.push_back(line);
        }
        if (lines.empty() || lines[0].compare(0, 15, "format_version ") != 0)
            p.fail("the second line must be 'format_version <n>'");
        const std::uint32_t version = p.unsignedValue("format_version", lines[0].substr(15));
        if (version != ManeuverNetworkModel::kFormatVersion)
            p.fail("unsupported model format version " + std::to_string(version) + " (this build reads version " +
                   std::to_string(ManeuverNetworkModel::kFormatVersion) + ")");

        ManeuverNetworkModel model;
        std::map<std::string, std::vector<std::string>> values;
        std::vector<TensorSpec> declared;
        for (std::size_t i = 1; i < lines.size(); ++i)
        {
            const std::string &line = lines[i];
            if (!line.empty() && line[0] == '#')
            {
                model.comments.push_back(line.size() > 2 && line[1] == ' ' ? line.substr(2) : line.substr(1));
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
                declared.push_back(spec);
                continue;
            }
            if (!declared.empty())
                p.fail("header line " + std::to_string(i + 2) + ": key '" + key + "' after the tensor list");
            if (values.count(key) != 0)
                p.fail("header key '" + key + "' appears twice");
            values[key] = words;
        }

        auto take = [&](const std::string &key, std::size_t count) -> std::vector<std::string> {
            const auto it = values.find(key);
            if (it == values.end())
                p.fail("missing header key '" + key + "'");
            if (it->second.size() != count)
                p.fail("header key '" + key + "' needs " + std::to_string(count) + " value" +
                       (count == 1 ? "" : "s") + ", has " + std::to_string(it->second.size()));
            std::vector<std::string> out = it->second;
            values.erase(it);
            return out;
        };
        ModelConfig &c = model.config;
        const std::string arch = take("architecture", 1)[0];
        if (arch == "fc")
            c.architecture = NetworkArchitecture::FC;
        else if (arch == "conv")
            c.architecture = NetworkArchitecture::Conv;
        else
            p.fail("architecture '" + arch + "' is not 'fc' or 'conv'");
        c.stateFeatures = p.unsignedValue("state_features", take("state_features", 1)[0]);
        c.setSize = p.unsignedValue("set_size", take("set_size", 1)[0]);
        c.maps.size = p.unsignedValue("map_size", take("map_size", 1)[0]);
        c.maps.resolution = p.doubleValue("map_resolution", take("map_resolution", 1)[0]);
        const std::string frame = take("map_frame", 1)[0];
        if (frame != "robot" && frame != "world")
            p.fail("map_frame '" + frame + "' is not 'robot' or 'world'");
        c.maps.robotFrame = frame == "robot";
        c.minSteps = p.unsignedValue("min_steps", take("min_steps", 1)[0]);
        c.maxSteps = p.unsignedValue("max_steps", take("max_steps", 1)[0]);
        c.propagationStep = p.doubleValue("propagation_step", take("propagation_step", 1)[0]);
        c.maxAcceleration = p.doubleValue("max_acceleration", take("max_acceleration", 1)[0]);
        c.stateEncoderWidth = p.unsignedValue("state_encoder_width", take("state_encoder_width", 1)[0]);
        c.mapEncoderWidth = p.unsignedValue("map_encoder_width", take("map_encoder_width", 1)[0]);
        c.headHidden = p.unsignedValue("head_hidden", take("head_hidden", 1)[0]);
        if (c.architecture == NetworkArchitecture::Conv)
        {
            const std::vector<std::string> channels = take("conv_channels", 2);
            c.convChannels1 = p.unsignedValue("conv_channels", channels[0]);
            c.convChannels2 = p.unsignedValue("conv_channels", channels[1]);
        }
        if (!values.empty())
            p.fail("unknown header key '" + values.begin()->first + "'" +
                   (values.begin()->first == "conv_channels" ? " (only conv models have conv channels)" : ""));
        try
        {
            c.validate();
        }
        catch (const std::invalid_argument &e)
        {
            p.fail(e.what());
        }

        // The declared tensors must be exactly those the architecture needs, in order.
        const std::vector<TensorSpec> specs = c.tensorSpecs();
        if (declared.size() != specs.size())
            p.fail("shape mismatch: the header declares " + std::to_string(declared.size()) + " tensors, a " + arch +
                   " model with set_size " + std::to_string(c.setSize) + " has " + std::to_string(specs.size()));
        std::size_t total = 0;
        for (std::size_t i = 0; i < specs.size(); ++i)
        {
            if (declared[i].name != specs[i].name)
                p.fail("tensor " + std::to_string(i) + " is '" + declared[i].name + "', expected '" + specs[i].name +
                       "'");
            if (declared[i].shape != specs[i].shape)
                p.fail("shape mismatch: tensor '" + specs[i].name + "' is " + shapeText(declared[i].shape) +
                       ", the header's architecture needs " + shapeText(specs[i].shape));
            total += specs[i].size();
        }
        const std::size_t available = bytes.size() - dataStart, needed = total * 4;
        if (available < needed)
            p.fail("truncated: " + std::to_string(available) + " bytes of tensor data, the header needs " +
                   std::to_string(needed));
        if (available > needed)
            p.fail(std::to_string(available - needed) + " unexpected bytes after the tensor data");

        const bool swap = !littleEndianHost();
        std::size_t offset = dataStart;
        for (const TensorSpec &spec : specs)
        {
            std::vector<float> t(spec.size());
            for (float &v : t)
            {
                char b[4];
                std::memcpy(b, bytes.data() + offset, 4);
                offset += 4;
                if (swap)
                {
                    std::swap(b[0], b[3]);
                    std::swap(b[1], b[2]);
                }
                std::memcpy(&v, b, 4);
            }
            model.tensors.push_back(std::move(t));
        }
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
