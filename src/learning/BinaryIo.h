#pragma once

// What the two binary file formats of learning/ share (data files, Dataset.cpp; model files, ModelFile.cpp):
// little-endian numbers independent of the host's byte order, and numbers in text that read back exactly.
// Internal to the library: not installed.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace ompl_dirt::binary_io
{
    inline void putU32(unsigned char *out, std::uint32_t v)
    {
        for (int b = 0; b < 4; ++b)
            out[b] = static_cast<unsigned char>(v >> (8 * b));
    }

    inline void putU64(unsigned char *out, std::uint64_t v)
    {
        for (int b = 0; b < 8; ++b)
            out[b] = static_cast<unsigned char>(v >> (8 * b));
    }

    inline void putF32(unsigned char *out, float v)
    {
        std::uint32_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        putU32(out, bits);
    }

    inline void putF64(unsigned char *out, double v)
    {
        std::uint64_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        putU64(out, bits);
    }

    inline std::uint32_t getU32(const unsigned char *in)
    {
        std::uint32_t v = 0;
        for (int b = 0; b < 4; ++b)
            v |= static_cast<std::uint32_t>(in[b]) << (8 * b);
        return v;
    }

    inline std::uint64_t getU64(const unsigned char *in)
    {
        std::uint64_t v = 0;
        for (int b = 0; b < 8; ++b)
            v |= static_cast<std::uint64_t>(in[b]) << (8 * b);
        return v;
    }

    inline float getF32(const unsigned char *in)
    {
        const std::uint32_t bits = getU32(in);
        float v;
        std::memcpy(&v, &bits, sizeof v);
        return v;
    }

    inline double getF64(const unsigned char *in)
    {
        const std::uint64_t bits = getU64(in);
        double v;
        std::memcpy(&v, &bits, sizeof v);
        return v;
    }

    /// The shortest decimal text ("%g" style) that reads back as exactly `value`: 0.1 rather than
    /// 0.10000000000000001. 15 significant digits always read back as written, so the search starts there.
    inline std::string shortestDecimal(double value)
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
}  // namespace ompl_dirt::binary_io
