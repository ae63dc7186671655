#include "lib/io/mat_matrix.h"

#include <cstring>
#include <vector>

namespace depthcap::mat_internal {
namespace {

// Data types (miINT8 ...) and array classes (mxDOUBLE_CLASS ...) of the format.
constexpr uint32_t kMiInt8 = 1;
constexpr uint32_t kMiInt32 = 5;
constexpr uint32_t kMiUint32 = 6;
constexpr uint32_t kCellClass = 1;
constexpr uint32_t kStructClass = 2;
constexpr uint32_t kObjectClass = 3;
constexpr uint32_t kCharClass = 4;
constexpr uint32_t kSparseClass = 5;
constexpr uint32_t kFirstNumericClass = 6;  // mxDOUBLE_CLASS
constexpr uint32_t kLastNumericClass = 15;  // mxUINT64_CLASS
constexpr uint32_t kComplexFlag = 0x0800;
constexpr size_t kMaxDimensions = 64;
constexpr size_t kMaxNameBytes = 256;

// Bytes per value of a numeric data type; 0 for the others.
uint32_t NumericTypeSize(uint32_t type) {
  switch (type) {
    case 1:
    case 2: return 1;  // miINT8, miUINT8
    case 3:
    case 4: return 2;  // miINT16, miUINT16
    case 5:
    case 6:
    case 7: return 4;  // miINT32, miUINT32, miSINGLE
    case 9:
    case 12:
    case 13: return 8;  // miDOUBLE, miINT64, miUINT64
    default: return 0;
  }
}

const char* NumericTypeName(uint32_t type) {
  switch (type) {
    case 1: return "int8";
    case 2: return "uint8";
    case 3: return "int16";
    case 4: return "uint16";
    case 5: return "int32";
    case 6: return "uint32";
    case 7: return "single";
    case 9: return "double";
    case 12: return "int64";
    case 13: return "uint64";
    default: return "non-numeric";
  }
}

uint64_t PadTo8(uint64_t n) { return (n + 7) / 8 * 8; }

// One sub-element's tag. Small elements (data of 1-4 bytes) keep it in the tag.
struct Tag {
  uint32_t type = 0;
  uint32_t bytes = 0;
  bool small = false;
  uint8_t inline_data[4] = {};
};

// Walks the sub-elements of one matrix element, keeping count of the bytes used.
class MatrixWalker {
 public:
  MatrixWalker(const std::string& where, ByteStream* in, bool swap, uint64_t size)
      : where_(where), in_(in), swap_(swap), size_(size) {}

  uint64_t used() const { return used_; }
  uint64_t left() const { return size_ - used_; }  // bytes of the matrix not read yet

  Status Error(const std::string& what) const { return Status::Corruption(where_ + ": " + what); }

  // Reads the tag of the sub-element called `what` ("the dimensions").
  Status NextTag(const char* what, Tag* tag) {
    if (size_ - used_ < 8) return Error(std::string("the matrix ends before ") + what);
    uint8_t raw[8];
    if (!in_->Read(raw, sizeof raw)) return Error(std::string("the data ends inside the tag of ") + what);
    used_ += 8;
    const uint32_t first = ReadWord(raw, swap_);
    if ((first >> 16) != 0) {
      tag->small = true;
      tag->type = first & 0xffffu;
      tag->bytes = first >> 16;
      if (tag->bytes > 4)
        return Error(std::string("the small element of ") + what + " claims " + std::to_string(tag->bytes) +
                     " bytes (at most 4)");
      // A small element's 4 data bytes follow its first word in file order.
      std::memcpy(tag->inline_data, raw + 4, 4);
      return Status::Ok();
    }
    tag->small = false;
    tag->type = first;
    tag->bytes = ReadWord(raw + 4, swap_);
    if (tag->bytes > size_ - used_) {
      return Error(std::string(what) + " declares " + std::to_string(tag->bytes) + " bytes, but only " +
                   std::to_string(size_ - used_) + " of the matrix are left");
    }
    return Status::Ok();
  }

  // The data of a sub-element (at most `limit` bytes of it are kept), then its padding.
  Status ReadData(const Tag& tag, const char* what, size_t limit, std::vector<uint8_t>* out) {
    if (tag.small) {
      out->assign(tag.inline_data, tag.inline_data + tag.bytes);
      return Status::Ok();
    }
    const size_t keep = tag.bytes < limit ? tag.bytes : limit;
    out->resize(keep);
    if (!in_->Read(out->data(), keep)) return Error(std::string("the data ends inside ") + what);
    used_ += keep;
    return SkipRest(tag, keep, what);
  }

  // Passes over a sub-element's data and padding.
  Status SkipData(const Tag& tag, const char* what) { return tag.small ? Status::Ok() : SkipRest(tag, 0, what); }

  // Passes over the whole next sub-element, whatever its type; its tag may declare
  // no more bytes than the matrix has left (NextTag).
  Status SkipElement(const char* what) {
    Tag tag;
    DEPTHCAP_RETURN_IF_ERROR(NextTag(what, &tag));
    return SkipData(tag, what);
  }

 private:
  // The padding after the last sub-element may be left out: only what the matrix
  // still holds of it is skipped.
  Status SkipRest(const Tag& tag, uint64_t done, const char* what) {
    uint64_t rest = PadTo8(tag.bytes) - done;
    if (rest > size_ - used_) rest = size_ - used_;
    if (!in_->Skip(rest)) return Error(std::string("the data ends inside ") + what);
    used_ += rest;
    return Status::Ok();
  }

  const std::string& where_;
  ByteStream* in_;
  bool swap_;
  uint64_t size_;
  uint64_t used_ = 0;
};

struct Dimensions {
  std::vector<uint32_t> sizes;
  uint64_t count = 1;  // their product

  std::string ToString() const {
    std::string s;
    for (size_t i = 0; i < sizes.size(); ++i) s += (i ? " x " : "") + std::to_string(sizes[i]);
    return s;
  }
};

Status ReadDimensions(MatrixWalker* walk, bool swap, Dimensions* dims) {
  Tag tag;
  DEPTHCAP_RETURN_IF_ERROR(walk->NextTag("the dimensions", &tag));
  if (tag.type != kMiInt32 || tag.bytes % 4 != 0 || tag.bytes < 8) {
    return walk->Error("the dimensions are not two or more int32 values (type " + std::to_string(tag.type) + ", " +
                       std::to_string(tag.bytes) + " bytes)");
  }
  if (tag.bytes / 4 > kMaxDimensions) {
    return walk->Error("the matrix has " + std::to_string(tag.bytes / 4) + " dimensions (at most " +
                       std::to_string(kMaxDimensions) + " are read)");
  }
  std::vector<uint8_t> raw;
  DEPTHCAP_RETURN_IF_ERROR(walk->ReadData(tag, "the dimensions", tag.bytes, &raw));
  for (size_t i = 0; i + 4 <= raw.size(); i += 4) {
    const int32_t d = static_cast<int32_t>(ReadWord(raw.data() + i, swap));
    if (d < 0)
      return walk->Error("dimension " + std::to_string(i / 4 + 1) + " is negative (" + std::to_string(d) + ")");
    const uint32_t size = static_cast<uint32_t>(d);
    if (size != 0 && dims->count > UINT64_MAX / 8 / size) return walk->Error("the dimensions' product overflows");
    dims->count *= size;
    dims->sizes.push_back(size);
  }
  return Status::Ok();
}

// The real or imaginary part of a numeric matrix: exactly count values of one type.
Status CheckNumericPart(MatrixWalker* walk, const char* part, const std::string& variable, const Dimensions& dims) {
  Tag tag;
  DEPTHCAP_RETURN_IF_ERROR(walk->NextTag(part, &tag));
  const uint32_t value_size = NumericTypeSize(tag.type);
  if (value_size == 0) {
    return walk->Error("variable '" + variable + "': " + part + " has data type " + std::to_string(tag.type) +
                       ", which is not numeric");
  }
  const uint64_t values = tag.bytes / value_size;
  if (tag.bytes % value_size != 0 || values != dims.count) {
    return walk->Error("variable '" + variable + "' is " + dims.ToString() + " (" + std::to_string(dims.count) +
                       " values), but its " + part + " holds " + std::to_string(tag.bytes) + " bytes (" +
                       std::to_string(values) + " " + NumericTypeName(tag.type) + " values)");
  }
  return walk->SkipData(tag, part);
}

// What a reader allocates from a non-numeric matrix's dimensions before it reads the
// content (libmatio: a pointer per cell, per field of every struct element, the
// characters, a sparse matrix's column index) must be backed by that content, so a
// file cannot ask for memory far beyond its own size: every cell and every field of a
// struct element is an element of 8 bytes or more, every character a byte or more, a
// sparse matrix's column index holds columns + 1 int32 values. The characters and a
// sparse matrix's parts (row index, column index, values) are each sized from their
// tags, so every such tag must declare no more than the matrix holds.
Status CountError(const MatrixWalker& walk, const std::string& variable, const Dimensions& dims, uint64_t units,
                  const char* unit, const char* each) {
  return walk.Error("variable '" + variable + "' is " + dims.ToString() + " (" + std::to_string(units) + " " + unit +
                    "), but its matrix has " + std::to_string(walk.left()) + " bytes left for them (" + each +
                    " each)");
}

// A struct's (or object's) field count: the field name length, then the names.
Status ReadFieldCount(MatrixWalker* walk, bool swap, bool object, uint64_t* fields) {
  if (object) DEPTHCAP_RETURN_IF_ERROR(walk->SkipElement("the class name"));
  Tag tag;
  DEPTHCAP_RETURN_IF_ERROR(walk->NextTag("the field name length", &tag));
  if (tag.type != kMiInt32 || tag.bytes != 4) return walk->Error("the field name length is not one int32 value");
  std::vector<uint8_t> raw;
  DEPTHCAP_RETURN_IF_ERROR(walk->ReadData(tag, "the field name length", 4, &raw));
  const int32_t length = static_cast<int32_t>(ReadWord(raw.data(), swap));
  if (length <= 0) return walk->Error("the field name length is " + std::to_string(length));
  DEPTHCAP_RETURN_IF_ERROR(walk->NextTag("the field names", &tag));
  if (tag.type != kMiInt8 || tag.bytes % static_cast<uint32_t>(length) != 0) {
    return walk->Error("the field names are not int8 names of " + std::to_string(length) + " bytes each");
  }
  *fields = tag.bytes / static_cast<uint32_t>(length);
  return walk->SkipData(tag, "the field names");
}

Status CheckNonNumericCount(MatrixWalker* walk, bool swap, uint32_t array_class, bool complex,
                            const std::string& variable, const Dimensions& dims) {
  switch (array_class) {
    case kCellClass:
      if (dims.count > walk->left() / 8) return CountError(*walk, variable, dims, dims.count, "cells", "8 or more");
      return Status::Ok();
    case kStructClass:
    case kObjectClass: {
      uint64_t fields = 0;
      DEPTHCAP_RETURN_IF_ERROR(ReadFieldCount(walk, swap, array_class == kObjectClass, &fields));
      if (fields != 0 && dims.count > walk->left() / 8 / fields) {
        return CountError(*walk, variable, dims, dims.count * fields, "fields in all", "8 or more");
      }
      return Status::Ok();
    }
    case kCharClass:
      if (dims.count > walk->left()) return CountError(*walk, variable, dims, dims.count, "characters", "1 or more");
      return walk->SkipElement("the character data");  // a reader sizes it by its tag
    case kSparseClass: {
      const uint64_t columns = dims.sizes.size() > 1 ? dims.sizes[1] : 0;
      if (columns + 1 > walk->left() / 4) {
        return CountError(*walk, variable, dims, columns + 1, "column index values", "4");
      }
      // A reader sizes each part by its tag.
      DEPTHCAP_RETURN_IF_ERROR(walk->SkipElement("the row index"));
      DEPTHCAP_RETURN_IF_ERROR(walk->SkipElement("the column index"));
      DEPTHCAP_RETURN_IF_ERROR(walk->SkipElement("the real part"));
      return complex ? walk->SkipElement("the imaginary part") : Status::Ok();
    }
    default: return Status::Ok();
  }
}

}  // namespace

bool MemoryStream::Read(uint8_t* out, size_t n) {
  if (n > size_ - pos_) return false;
  if (n > 0) std::memcpy(out, data_ + pos_, n);
  pos_ += n;
  return true;
}

bool MemoryStream::Skip(uint64_t n) {
  if (n > size_ - pos_) return false;
  pos_ += static_cast<size_t>(n);
  return true;
}

uint32_t ReadWord(const uint8_t* p, bool swap) {
  const uint32_t le = static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 |
                      static_cast<uint32_t>(p[2]) << 16 | static_cast<uint32_t>(p[3]) << 24;
  if (!swap) return le;
  return (le >> 24) | ((le >> 8) & 0xff00u) | ((le << 8) & 0xff0000u) | (le << 24);
}

Status CheckMatrixContent(const std::string& where, ByteStream* in, bool swap, uint64_t size, uint64_t* used) {
  MatrixWalker walk(where, in, swap, size);
  *used = 0;
  if (size == 0) return Status::Ok();  // an empty matrix element: no array at all
  Tag tag;
  DEPTHCAP_RETURN_IF_ERROR(walk.NextTag("the array flags", &tag));
  if (tag.type != kMiUint32 || tag.bytes != 8 || tag.small) {
    return walk.Error("the array flags are not two uint32 values (type " + std::to_string(tag.type) + ", " +
                      std::to_string(tag.bytes) + " bytes)");
  }
  std::vector<uint8_t> flags;
  DEPTHCAP_RETURN_IF_ERROR(walk.ReadData(tag, "the array flags", 8, &flags));
  const uint32_t flag_word = ReadWord(flags.data(), swap);
  const uint32_t array_class = flag_word & 0xffu;
  const bool complex = (flag_word & kComplexFlag) != 0;

  Dimensions dims;
  DEPTHCAP_RETURN_IF_ERROR(ReadDimensions(&walk, swap, &dims));

  DEPTHCAP_RETURN_IF_ERROR(walk.NextTag("the array name", &tag));
  if (tag.type != kMiInt8) return walk.Error("the array name has data type " + std::to_string(tag.type) + ", not int8");
  std::vector<uint8_t> name_bytes;
  DEPTHCAP_RETURN_IF_ERROR(walk.ReadData(tag, "the array name", kMaxNameBytes, &name_bytes));
  std::string name;
  for (uint8_t c : name_bytes) name += c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?';  // for messages

  if (array_class >= kFirstNumericClass && array_class <= kLastNumericClass) {
    DEPTHCAP_RETURN_IF_ERROR(CheckNumericPart(&walk, "real part", name, dims));
    if (complex) DEPTHCAP_RETURN_IF_ERROR(CheckNumericPart(&walk, "imaginary part", name, dims));
  } else {
    DEPTHCAP_RETURN_IF_ERROR(CheckNonNumericCount(&walk, swap, array_class, complex, name, dims));
  }
  *used = walk.used();
  return Status::Ok();
}

}  // namespace depthcap::mat_internal
