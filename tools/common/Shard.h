#pragma once

// --shard K/N, shared by ompl_dirt_benchmark and ompl_dirt_collect: the K-th (from 1) of N equal contiguous parts of
// a sequence of work items (the benchmark's (world, run) cells, the collection's worlds). Every item is in exactly one
// part, the parts' sizes differ by at most one, and part K of N is the same whatever machine or process runs it, so
// the parts of a sweep can run anywhere (a Slurm job array, GNU parallel) and be merged afterwards.

#include <string>

namespace ompl_dirt::cli
{
    struct Shard
    {
        unsigned int index = 1;  ///< K, from 1 to count
        unsigned int count = 1;  ///< N; 1 is the whole, unsharded

        bool sharded() const
        {
            return count > 1;
        }

        /// "2/4".
        std::string text() const;

        /// "shard-2-of-4", K padded with zeros to N's width ("shard-02-of-12") so that name order is shard order.
        std::string label() const;
    };

    constexpr unsigned int kMaxShards = 100000;

    /// "K/N" with 1 <= K <= N <= kMaxShards; else a UsageError naming `flag`.
    Shard parseShard(const std::string &flag, const std::string &value);

    /// The items [begin, end) of `shard` among the items 0 .. total - 1: [floor((K-1) total / N), floor(K total / N)).
    struct ItemRange
    {
        unsigned long long begin = 0, end = 0;

        unsigned long long size() const
        {
            return end - begin;
        }
    };
    ItemRange shardItems(const Shard &shard, unsigned long long total);
}  // namespace ompl_dirt::cli
