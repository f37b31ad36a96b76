// The model file format does not drift: the shipped models read and written again are the same bytes.

#include "ompl_dirt/learning/ModelFile.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

using namespace ompl_dirt;

TEST(ModelFileFormat, ShippedModelsWriteBackByteForByte)
{
    for (const char *name : {"fc.model", "conv.model", "v1/fc.model", "v1/conv.model"})
    {
        const std::string path = std::string(OMPL_DIRT_SOURCE_DIR) + "/models/" + name;
        std::ifstream in(path, std::ios::binary);
        ASSERT_TRUE(in) << path;
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        EXPECT_EQ(serializeModel(parseModel(bytes, path)), bytes) << name;
    }
}
