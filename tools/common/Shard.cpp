#include "common/Shard.h"

#include "common/CommandLineSupport.h"

namespace ompl_dirt::cli
{
    std::string Shard::text() const
    {
        return std::to_string(index) + "/" + std::to_string(count);
    }

    std::string Shard::label() const
    {
        const std::string total = std::to_string(count);
        std::string part = std::to_string(index);
        part.insert(0, total.size() - part.size(), '0');
        return "shard-" + part + "-of-" + total;
    }

    Shard parseShard(const std::string &flag, const std::string &value)
    {
        const std::size_t slash = value.find('/');
        if (slash == std::string::npos) badValue(flag, value, "K/N, the K-th of N parts (K from 1 to N, e.g. 2/4)");
        Shard shard;
        shard.count = static_cast<unsigned int>(parseInteger(flag, value.substr(slash + 1), 1, kMaxShards));
        shard.index = static_cast<unsigned int>(parseInteger(flag, value.substr(0, slash), 1, shard.count));
        return shard;
    }

    ItemRange shardItems(const Shard &shard, unsigned long long total)
    {
        // total < 2^64 / kMaxShards in every use (at most 1000 runs of at most 2^32 worlds), so the products fit.
        const auto boundary = [&](unsigned long long k) { return k * total / shard.count; };
        return {boundary(shard.index - 1), boundary(shard.index)};
    }
}  // namespace ompl_dirt::cli
