// --shard K/N: its parsing, its log label, and the parts it cuts a sequence of work items into.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "common/CommandLineSupport.h"
#include "common/Shard.h"

namespace cli = ompl_dirt::cli;

TEST(Shard, ParsesKOfNCountingFromOne)
{
    const cli::Shard shard = cli::parseShard("shard", "2/4");
    EXPECT_EQ(shard.index, 2u);
    EXPECT_EQ(shard.count, 4u);
    EXPECT_TRUE(shard.sharded());
    EXPECT_EQ(shard.text(), "2/4");
    EXPECT_FALSE(cli::parseShard("shard", "1/1").sharded());
}

TEST(Shard, RejectsMalformedAndOutOfRangeText)
{
    for (const std::string bad : {"", "2", "/4", "2/", "0/4", "5/4", "-1/4", "2/0", "2/4/8", "a/4", "2/4 ", " 2/4",
                                  "1/100001", "99999999999999999999/4"})
        EXPECT_THROW(cli::parseShard("shard", bad), cli::UsageError) << "'" << bad << "'";
    try
    {
        cli::parseShard("shard", "0/4");
        FAIL() << "0/4 parsed";
    }
    catch (const cli::UsageError &e)
    {
        EXPECT_NE(std::string(e.what()).find("--shard"), std::string::npos) << e.what();
    }
}

TEST(Shard, LabelsSortInShardOrder)
{
    EXPECT_EQ(cli::parseShard("shard", "3/4").label(), "shard-3-of-4");
    EXPECT_EQ(cli::parseShard("shard", "3/12").label(), "shard-03-of-12");
    EXPECT_EQ(cli::parseShard("shard", "12/12").label(), "shard-12-of-12");
    EXPECT_LT(cli::parseShard("shard", "9/100").label(), cli::parseShard("shard", "10/100").label());
}

TEST(Shard, PartsCoverEveryItemOnceAndDifferByAtMostOne)
{
    for (unsigned long long total : {1ull, 2ull, 7ull, 60ull, 101ull, 30000ull})
        for (unsigned int count = 1; count <= 13 && count <= total; ++count)
        {
            unsigned long long next = 0, smallest = total, largest = 0;
            for (unsigned int k = 1; k <= count; ++k)
            {
                const cli::ItemRange part = cli::shardItems({k, count}, total);
                EXPECT_EQ(part.begin, next) << k << "/" << count << " of " << total;
                next = part.end;
                smallest = std::min(smallest, part.size());
                largest = std::max(largest, part.size());
            }
            EXPECT_EQ(next, total) << count << " parts of " << total;
            EXPECT_LE(largest - smallest, 1u) << count << " parts of " << total;
        }
}

TEST(Shard, TheWholeIsOneShard)
{
    const cli::ItemRange whole = cli::shardItems({}, 42);
    EXPECT_EQ(whole.begin, 0u);
    EXPECT_EQ(whole.end, 42u);
    // The largest totals the tools give (2^32 worlds) do not overflow the boundaries.
    const unsigned long long worlds = 1ull << 32;
    EXPECT_EQ(cli::shardItems({cli::kMaxShards, cli::kMaxShards}, worlds).end, worlds);
}
