#pragma once
// Byte counts as people write and read them: "8G", "512MiB", "1.5TB" in flags, "51.5 GB" in
// messages. Decimal units (k, M, G, T: powers of 1000) and binary ones (Ki, Mi, Gi, Ti: powers
// of 1024), each with or without a trailing "B".
#include <cstdint>
#include <string>

namespace ft {

// Parses a byte count: a non-negative number and an optional unit. Throws ft::InputError naming
// `flag` and the accepted forms otherwise.
std::int64_t ParseByteSize(const std::string& text, const std::string& flag);

// "512 B", "3.2 kB", "51.5 GB": decimal units, three significant digits at most.
std::string FormatBytes(std::int64_t bytes);

}  // namespace ft
