// Argument formatting: enums by the parameter's group, bitmasks as | lists,
// strings quoted and truncated, pointers in hex (or stable tokens).
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <mutex>
#include <unordered_map>

#include "spy_internal.h"

namespace spy {

namespace {

constexpr size_t kMaxString = 64;      // characters of a string argument
constexpr int64_t kMaxStrings = 4;     // elements of a string array

const spy_enum *find_value(const spy_enum *first, unsigned count, uint32_t value) {
  const spy_enum *end = first + count;
  const spy_enum *it = std::lower_bound(
      first, end, value, [](const spy_enum &e, uint32_t v) { return e.value < v; });
  return it != end && it->value == value ? it : nullptr;
}

void put_bool(Line &line, uint64_t v, unsigned ns) {
  static const char *const names[][2] = {
      {"GL_FALSE", "GL_TRUE"}, {"False", "True"}, {"EGL_FALSE", "EGL_TRUE"}, {"GL_FALSE", "GL_TRUE"}};
  if (v <= 1) {
    line.put(names[ns < 4 ? ns : 0][v]);
  } else {
    line.put_hex(v);
    line.put(" /* invalid boolean */");
  }
}

void put_enum(Line &line, const spy_param &p, uint64_t v, bool soft) {
  uint32_t value = static_cast<uint32_t>(v);
  const char *name = p.group == 0xFFFF ? gl_enum_name(value) : group_name_of(p.group, value);
  if (name && v <= 0xFFFFFFFFu) {
    line.put(name);
  } else if (soft) {
    line.put_int(static_cast<int64_t>(v));
  } else {
    line.put_hex(v);
    line.put(" /* invalid ");
    line.put(p.group == 0xFFFF ? "GLenum" : spy_groups[p.group].name);
    line.put(" */");
  }
}

void put_bitmask(Line &line, const spy_param &p, uint64_t v) {
  if (p.group == 0xFFFF) {
    line.put_hex(v);
    return;
  }
  const spy_group &g = spy_groups[p.group];
  const spy_enum *members = spy_enum_entries + g.first;
  if (const spy_enum *exact = find_value(members, g.count, static_cast<uint32_t>(v)); exact && v <= 0xFFFFFFFFu) {
    line.put(exact->name);  // GL_ALL_ATTRIB_BITS, or a zero-valued name
    return;
  }
  if (v == 0) {
    line.put('0');
    return;
  }
  // Highest bit first, as GL programs usually write them (COLOR | DEPTH).
  uint64_t rest = v;
  bool first = true;
  for (unsigned i = g.count; i-- > 0;) {
    uint32_t bit = members[i].value;
    if (bit == 0 || (bit & (bit - 1)) != 0 || (rest & bit) == 0)
      continue;  // single bits only: multi-bit names were tried as exact matches
    if (!first)
      line.put(" | ");
    line.put(members[i].name);
    rest &= ~static_cast<uint64_t>(bit);
    first = false;
  }
  if (rest) {
    if (!first)
      line.put(" | ");
    line.put_hex(rest);
  }
}

// Copies up to n bytes from `from` into `to` without faulting: the kernel
// reads them (process_vm_readv on ourselves), one piece per page, so a
// string that runs into an unmapped page still yields its first part.
// Returns the bytes copied; 0 for a wild pointer.
size_t copy_readable(const void *from, char *to, size_t n) {
  const uintptr_t start = reinterpret_cast<uintptr_t>(from);
  static const uintptr_t page = static_cast<uintptr_t>(sysconf(_SC_PAGESIZE));
  size_t done = 0;
  while (done < n) {
    const uintptr_t at = start + done;
    const size_t piece = std::min<size_t>(n - done, page - at % page);
    struct iovec local = {to + done, piece}, remote = {reinterpret_cast<void *>(at), piece};
    if (process_vm_readv(getpid(), &local, 1, &remote, 1, 0) != static_cast<ssize_t>(piece))
      break;
    done += piece;
  }
  return done;
}

// A value of pointer type the application passed: read it only if readable.
bool read_pointer_at(const void *address, uint64_t *value) {
  const void *p = nullptr;
  if (copy_readable(address, reinterpret_cast<char *>(&p), sizeof p) != sizeof p)
    return false;
  *value = reinterpret_cast<uintptr_t>(p);
  return true;
}

void put_string(Line &line, const char *address) {
  if (!address) {
    line.put("NULL");
    return;
  }
  // One more byte than is printed, to know whether to add "...".
  char s[kMaxString + 2] = {};
  const size_t readable = copy_readable(address, s, kMaxString + 1);
  if (readable == 0) {
    format_pointer(line, reinterpret_cast<uintptr_t>(address));
    line.put(" /* unreadable */");
    return;
  }
  line.put('"');
  size_t i = 0;
  for (; i < readable && s[i] && i < kMaxString; ++i) {
    char c = s[i];
    if (c == '"' || c == '\\') {
      line.put('\\');
      line.put(c);
    } else if (c == '\n') {
      line.put("\\n");
    } else if (static_cast<unsigned char>(c) < 0x20) {
      line.put("\\x");
      line.put("0123456789abcdef"[(c >> 4) & 15]);
      line.put("0123456789abcdef"[c & 15]);
    } else {
      line.put(c);
    }
  }
  line.put('"');
  if (i < readable && s[i])
    line.put("...");
  else if (i == readable && i < kMaxString)
    line.put(" /* unreadable after this */");
}

}  // namespace

// --- Line -----------------------------------------------------------------

void Line::put(const char *s) { put(s, std::strlen(s)); }

void Line::put(const char *s, size_t n) {
  n = std::min(n, capacity - 2 - size);
  std::memcpy(text + size, s, n);
  size += n;
}

void Line::put_int(int64_t v) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  put(buf, static_cast<size_t>(r.ptr - buf));
}

void Line::put_uint(uint64_t v) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  put(buf, static_cast<size_t>(r.ptr - buf));
}

void Line::put_hex(uint64_t v) {
  char buf[24] = "0x";
  auto r = std::to_chars(buf + 2, buf + sizeof buf, v, 16);
  put(buf, static_cast<size_t>(r.ptr - buf));
}

// Shortest text that reads back as the same value.
void Line::put_double(double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  put(buf, static_cast<size_t>(r.ptr - buf));
}

void Line::put_float(float v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  put(buf, static_cast<size_t>(r.ptr - buf));
}

// --- lookups ----------------------------------------------------------------

const char *group_name_of(unsigned group, uint32_t value) {
  if (group >= spy_group_count)
    return nullptr;
  const spy_group &g = spy_groups[group];
  const spy_enum *e = find_value(spy_enum_entries + g.first, g.count, value);
  return e ? e->name : nullptr;
}

const char *gl_enum_name(uint32_t value) {
  const spy_enum *e = find_value(spy_gl_enums, spy_gl_enum_count, value);
  return e ? e->name : nullptr;
}

// Under --deterministic a pointer prints as the order it was first seen in.
void format_pointer(Line &line, uint64_t value) {
  if (value == 0) {
    line.put("NULL");
    return;
  }
  if (!config().deterministic) {
    line.put_hex(value);
    return;
  }
  static std::mutex lock;
  static std::unordered_map<uint64_t, uint64_t> tokens;
  uint64_t token;
  {
    std::lock_guard<std::mutex> guard(lock);
    token = tokens.emplace(value, tokens.size() + 1).first->second;
  }
  line.put("<ptr");
  line.put_uint(token);
  line.put('>');
}

// --- values -----------------------------------------------------------------

void format_value(Line &line, const spy_param &p, unsigned ns, const spy_arg *args, unsigned index) {
  const spy_arg &a = args[index];
  switch (p.kind) {
  case SPY_K_INT: line.put_int(a.i); break;
  case SPY_K_UINT: line.put_uint(a.u); break;
  case SPY_K_HEX: line.put_hex(a.u); break;
  case SPY_K_FLOAT: line.put_float(static_cast<float>(a.d)); break;
  case SPY_K_DOUBLE: line.put_double(a.d); break;
  case SPY_K_BOOL: put_bool(line, a.u, ns); break;
  case SPY_K_ENUM: put_enum(line, p, a.u, false); break;
  case SPY_K_ENUM_SOFT: put_enum(line, p, static_cast<uint64_t>(a.i), true); break;
  case SPY_K_BITMASK: put_bitmask(line, p, a.u); break;
  case SPY_K_STRING: put_string(line, reinterpret_cast<const char *>(static_cast<uintptr_t>(a.u))); break;
  case SPY_K_STRINGS: {
    // Addresses as integers: pointer arithmetic past a wild value is undefined.
    const uintptr_t strings = static_cast<uintptr_t>(a.u);
    int64_t count = args[p.aux].i;
    if (!strings || count < 0) {
      format_pointer(line, a.u);
      break;
    }
    line.put('[');
    for (int64_t i = 0; i < count && i < kMaxStrings; ++i) {
      if (i)
        line.put(", ");
      uint64_t element = 0;
      if (read_pointer_at(reinterpret_cast<const void *>(strings + static_cast<uintptr_t>(i) * sizeof(void *)), &element))
        put_string(line, reinterpret_cast<const char *>(static_cast<uintptr_t>(element)));
      else
        line.put("/* unreadable */");
    }
    if (count > kMaxStrings)
      line.put(", ...");
    line.put(']');
    break;
  }
  default: format_pointer(line, a.u); break;
  }
}

void format_call(Line &line, unsigned command, const spy_arg *args) {
  const spy_command &c = spy_commands[command];
  line.put(c.name);
  line.put('(');
  for (unsigned i = 0; i < c.nparams; ++i) {
    if (i)
      line.put(", ");
    format_value(line, c.params[i], c.ns, args, i);
  }
  line.put(')');
}

void format_result(Line &line, unsigned command, const spy_arg &result) {
  const spy_command &c = spy_commands[command];
  if (c.result.kind == SPY_K_VOID)
    return;
  line.put(" = ");
  // A returned string is the driver's (vendor, version, extensions): it
  // changes with every driver update, so a reproducible trace names it.
  if (c.result.kind == SPY_K_STRING && config().deterministic && result.u) {
    line.put("<driver string>");
    return;
  }
  format_value(line, c.result, c.ns, &result, 0);
}

}  // namespace spy
