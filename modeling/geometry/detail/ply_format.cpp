// Stanford PLY: a text header declaring elements and their properties, then the element data in
// ASCII, binary little-endian or binary big-endian. Only the vertex positions and the face
// vertex lists are kept; every other element and property is read past, so the whole header has
// to be understood even where its data is unused.

#include "modeling/geometry/detail/mesh_formats.hpp"
#include "modeling/geometry/detail/text_cursor.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace srps::modeling::detail {
namespace {

using Scan = TextCursor::Scan;

enum class Type : std::uint8_t {
  kInt8,
  kUInt8,
  kInt16,
  kUInt16,
  kInt32,
  kUInt32,
  kFloat32,
  kFloat64
};

std::optional<Type> typeNamed(std::string_view name) {
  struct Named {
    std::string_view name;
    Type type;
  };
  static constexpr Named kNames[] = {
      {"char", Type::kInt8},      {"int8", Type::kInt8},       {"uchar", Type::kUInt8},
      {"uint8", Type::kUInt8},    {"short", Type::kInt16},     {"int16", Type::kInt16},
      {"ushort", Type::kUInt16},  {"uint16", Type::kUInt16},   {"int", Type::kInt32},
      {"int32", Type::kInt32},    {"uint", Type::kUInt32},     {"uint32", Type::kUInt32},
      {"float", Type::kFloat32},  {"float32", Type::kFloat32}, {"double", Type::kFloat64},
      {"float64", Type::kFloat64}};
  for (const Named& n : kNames) {
    if (n.name == name) return n.type;
  }
  return std::nullopt;
}

std::size_t sizeOf(Type type) {
  switch (type) {
    case Type::kInt8:
    case Type::kUInt8:
      return 1;
    case Type::kInt16:
    case Type::kUInt16:
      return 2;
    case Type::kInt32:
    case Type::kUInt32:
    case Type::kFloat32:
      return 4;
    case Type::kFloat64:
      return 8;
  }
  return 0;
}

bool isInteger(Type type) { return type != Type::kFloat32 && type != Type::kFloat64; }

struct Property {
  std::string name;
  Type type = Type::kFloat32;  // the item type, for a list
  bool is_list = false;
  Type count_type = Type::kUInt8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
  std::size_t line = 0;
};

enum class Encoding { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

struct Header {
  Encoding encoding = Encoding::kAscii;
  std::vector<Element> elements;
};

Header readHeader(const std::string& path, std::string_view bytes, TextCursor& in) {
  const bool magic = bytes.starts_with("ply\n") || bytes.starts_with("ply\r\n");
  if (!magic) in.fail("not a PLY file: the first line is not 'ply'");
  in.skipLine();

  Header header;
  bool has_format = false;
  for (;;) {
    if (!in.skipToToken()) in.fail("the header ends without 'end_header'");
    const std::string_view keyword = in.token();
    if (keyword == "format") {
      const std::string_view encoding = in.token();
      if (encoding == "ascii") {
        header.encoding = Encoding::kAscii;
      } else if (encoding == "binary_little_endian") {
        header.encoding = Encoding::kBinaryLittleEndian;
      } else if (encoding == "binary_big_endian") {
        header.encoding = Encoding::kBinaryBigEndian;
      } else {
        in.fail(cat("unknown PLY format ", TextCursor::quote(encoding)));
      }
      has_format = true;
    } else if (keyword == "comment" || keyword == "obj_info") {
      // free text
    } else if (keyword == "element") {
      Element element;
      element.line = in.line();
      element.name = std::string(in.token());
      if (element.name.empty()) in.fail("element without a name");
      std::int64_t count = 0;
      if (in.scanInt(count) != Scan::kOk) {
        in.fail(
            cat("element '", element.name, "': expected a count but found ", in.describeNext()));
      }
      if (count < 0) in.fail(cat("element '", element.name, "' has a negative count ", count));
      element.count = static_cast<std::uint64_t>(count);
      for (const Element& other : header.elements) {
        if (other.name == element.name) in.fail(cat("a second '", element.name, "' element"));
      }
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) in.fail("property before any element");
      Property property;
      std::string_view type_name = in.token();
      if (type_name == "list") {
        property.is_list = true;
        const std::string_view count_name = in.token();
        const auto count_type = typeNamed(count_name);
        if (!count_type) in.fail(cat("unknown property type ", TextCursor::quote(count_name)));
        if (!isInteger(*count_type)) {
          in.fail(
              cat("list length type ", TextCursor::quote(count_name), " is not an integer type"));
        }
        property.count_type = *count_type;
        type_name = in.token();
      }
      const auto type = typeNamed(type_name);
      if (!type) in.fail(cat("unknown property type ", TextCursor::quote(type_name)));
      property.type = *type;
      property.name = std::string(in.token());
      if (property.name.empty()) in.fail("property without a name");
      header.elements.back().properties.push_back(std::move(property));
    } else if (keyword == "end_header") {
      in.skipLine();
      break;
    } else {
      in.fail(cat("unknown header keyword ", TextCursor::quote(keyword)));
    }
    in.skipLine();
  }
  if (!has_format) throwMeshError(cat(path, ": the PLY header has no 'format' line"));
  // Entries without properties take no bytes, so nothing bounds their count by the file's size:
  // skipping 2e13 of them would never end.
  for (const Element& element : header.elements) {
    if (element.properties.empty() && element.count > 0)
      throwMeshError(cat(path, ":", element.line, ": element '", element.name, "' has ",
                         element.count, " entries but no properties"));
  }
  return header;
}

// Which properties of the vertex and face elements carry the mesh.
struct Layout {
  const Element* vertex = nullptr;
  int coordinate_of[3] = {-1, -1, -1};  // property index of x, y, z
  const Element* face = nullptr;
  int indices = -1;  // property index of the face's vertex list
};

Layout findLayout(const std::string& path, const Header& header) {
  Layout layout;
  for (const Element& element : header.elements) {
    if (element.name == "vertex") layout.vertex = &element;
    if (element.name == "face") layout.face = &element;
  }
  if (layout.vertex == nullptr) throwMeshError(cat(path, ": the PLY header has no vertex element"));
  const Element& vertex = *layout.vertex;
  if (vertex.count > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
    throwMeshError(cat(path, ':', vertex.line, ": ", vertex.count, " vertices are too many"));
  }
  static constexpr const char* kAxes[3] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    for (std::size_t p = 0; p < vertex.properties.size(); ++p) {
      if (vertex.properties[p].name == kAxes[axis])
        layout.coordinate_of[axis] = static_cast<int>(p);
    }
    const int found = layout.coordinate_of[axis];
    if (found < 0) {
      throwMeshError(
          cat(path, ':', vertex.line, ": the vertex element has no '", kAxes[axis], "' property"));
    }
    if (vertex.properties[static_cast<std::size_t>(found)].is_list) {
      throwMeshError(
          cat(path, ':', vertex.line, ": vertex property '", kAxes[axis], "' is a list"));
    }
  }
  if (layout.face != nullptr) {
    const Element& face = *layout.face;
    for (std::size_t p = 0; p < face.properties.size(); ++p) {
      const Property& property = face.properties[p];
      if (property.is_list &&
          (property.name == "vertex_indices" || property.name == "vertex_index")) {
        layout.indices = static_cast<int>(p);
        if (!isInteger(property.type)) {
          throwMeshError(cat(path, ':', face.line, ": face property '", property.name,
                             "' does not have an integer type"));
        }
      }
    }
    if (layout.indices < 0) {
      throwMeshError(cat(path, ':', face.line, ": the face element has no 'vertex_indices' list"));
    }
  }
  return layout;
}

// Where the reader is, for messages from deep inside the value readers.
struct Item {
  const char* element = "";
  std::uint64_t index = 0;
  std::uint64_t count = 0;
};

class AsciiSource {
 public:
  AsciiSource(TextCursor& in) : in_(in) {}

  void begin(const Item& item) { item_ = item; }

  double real(Type) {
    double value = 0.0;
    next();
    if (in_.scanDouble(value) != Scan::kOk) {
      fail(cat(item_.element, ' ', item_.index, ": expected a number but found ",
               in_.describeNext()));
    }
    return value;
  }
  std::int64_t integer(Type) {
    std::int64_t value = 0;
    next();
    if (in_.scanInt(value) != Scan::kOk) {
      fail(cat(item_.element, ' ', item_.index, ": expected an integer but found ",
               in_.describeNext()));
    }
    return value;
  }
  void skip(Type type) {
    if (isInteger(type)) {
      integer(type);
    } else {
      real(type);
    }
  }
  void skipItems(Type type, std::int64_t n) {
    for (std::int64_t k = 0; k < n; ++k) skip(type);
  }

  [[noreturn]] void fail(std::string_view message) const { in_.fail(message); }

 private:
  void next() {
    if (!in_.skipToToken()) {
      in_.fail(cat("file ends in ", item_.element, ' ', item_.index, "; the header announces ",
                   item_.count));
    }
  }

  TextCursor& in_;
  Item item_;
};

template <bool kSwap>
class BinarySource {
 public:
  BinarySource(const std::string& path, std::string_view bytes, std::size_t offset)
      : path_(path), bytes_(bytes), pos_(offset) {}

  void begin(const Item& item) {
    item_ = item;
    item_start_ = pos_;
  }

  template <class T>
  T scalar(Type type) {
    switch (type) {
      case Type::kInt8:
        return static_cast<T>(load<std::int8_t>());
      case Type::kUInt8:
        return static_cast<T>(load<std::uint8_t>());
      case Type::kInt16:
        return static_cast<T>(load<std::int16_t>());
      case Type::kUInt16:
        return static_cast<T>(load<std::uint16_t>());
      case Type::kInt32:
        return static_cast<T>(load<std::int32_t>());
      case Type::kUInt32:
        return static_cast<T>(load<std::uint32_t>());
      case Type::kFloat32:
        return static_cast<T>(load<float>());
      case Type::kFloat64:
        return static_cast<T>(load<double>());
    }
    return T{};
  }

  double real(Type type) { return scalar<double>(type); }
  // Only called for integer types (the header check makes sure of it): a float converted to an
  // integer could be out of range.
  std::int64_t integer(Type type) { return scalar<std::int64_t>(type); }
  void skip(Type type) { advance(sizeOf(type)); }
  void skipItems(Type type, std::int64_t n) {
    const std::size_t size = sizeOf(type);
    if (static_cast<std::uint64_t>(n) > (bytes_.size() - pos_) / size) {
      truncated();
    }
    pos_ += static_cast<std::size_t>(n) * size;
  }

  [[noreturn]] void fail(std::string_view message) const {
    throwMeshError(cat(path_, ": byte ", item_start_, ": ", message));
  }

 private:
  [[noreturn]] void truncated() const {
    throwMeshError(cat(path_, ": truncated at byte ", bytes_.size(), ": ", item_.element, ' ',
                       item_.index, " is incomplete; the header announces ", item_.count));
  }
  void advance(std::size_t n) {
    if (bytes_.size() - pos_ < n) truncated();
    pos_ += n;
  }
  template <class T>
  T load() {
    if (bytes_.size() - pos_ < sizeof(T)) truncated();
    const char* p = bytes_.data() + pos_;
    pos_ += sizeof(T);
    if constexpr (sizeof(T) == 1) {
      return static_cast<T>(static_cast<unsigned char>(*p));
    } else {
      using Bits =
          std::conditional_t<sizeof(T) == 2, std::uint16_t,
                             std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>;
      Bits bits;
      std::memcpy(&bits, p, sizeof bits);
      if constexpr (kSwap) {
        if constexpr (sizeof(T) == 2) {
          bits = __builtin_bswap16(bits);
        } else if constexpr (sizeof(T) == 4) {
          bits = __builtin_bswap32(bits);
        } else {
          bits = __builtin_bswap64(bits);
        }
      }
      return std::bit_cast<T>(bits);
    }
  }

  const std::string& path_;
  std::string_view bytes_;
  std::size_t pos_;
  std::size_t item_start_ = 0;
  Item item_;
};

template <class Source>
void skipProperty(Source& source, const Property& property) {
  if (!property.is_list) {
    source.skip(property.type);
    return;
  }
  const std::int64_t n = source.integer(property.count_type);
  if (n < 0) source.fail(cat("list '", property.name, "' has negative length ", n));
  source.skipItems(property.type, n);
}

template <class Source>
void readBody(Source& source, const Header& header, const Layout& layout, std::size_t bytes_left,
              Mesh& mesh, PolygonList& faces) {
  const int vertex_count = static_cast<int>(layout.vertex->count);
  std::vector<int> corners;
  bool have_vertices = false;
  for (const Element& element : header.elements) {
    const std::vector<Property>& properties = element.properties;
    if (&element == layout.vertex) {
      // A count from a corrupt header must not allocate more than the file could hold.
      mesh.vertices.reserve(std::min<std::size_t>(element.count, bytes_left / 3 + 1));
      for (std::uint64_t i = 0; i < element.count; ++i) {
        source.begin({"vertex", i, element.count});
        double c[3] = {0.0, 0.0, 0.0};
        for (std::size_t p = 0; p < properties.size(); ++p) {
          const int as_int = static_cast<int>(p);
          if (as_int == layout.coordinate_of[0]) {
            c[0] = source.real(properties[p].type);
          } else if (as_int == layout.coordinate_of[1]) {
            c[1] = source.real(properties[p].type);
          } else if (as_int == layout.coordinate_of[2]) {
            c[2] = source.real(properties[p].type);
          } else {
            skipProperty(source, properties[p]);
          }
        }
        const Eigen::Vector3d v(c[0], c[1], c[2]);
        if (const std::string bad = coordinateDefect(v); !bad.empty()) {
          source.fail(cat("vertex ", i, " has ", bad));
        }
        mesh.vertices.push_back(v);
      }
      have_vertices = true;
    } else if (&element == layout.face) {
      const auto likely = std::min<std::size_t>(element.count, bytes_left / 4 + 1);
      if (have_vertices) {
        mesh.triangles.reserve(likely);
      } else {
        faces.reserve(likely, 3 * likely);
      }
      for (std::uint64_t f = 0; f < element.count; ++f) {
        source.begin({"face", f, element.count});
        for (std::size_t p = 0; p < properties.size(); ++p) {
          const Property& property = properties[p];
          if (static_cast<int>(p) != layout.indices) {
            skipProperty(source, property);
            continue;
          }
          const std::int64_t n = source.integer(property.count_type);
          if (n < 3) source.fail(cat("face ", f, " has ", n, " vertices; a face needs at least 3"));
          corners.clear();
          for (std::int64_t k = 0; k < n; ++k) {
            const std::int64_t index = source.integer(property.type);
            if (index < 0 || index >= vertex_count) {
              source.fail(cat("face ", f, " refers to vertex ", index, " but the file has ",
                              vertex_count, " vertices"));
            }
            corners.push_back(static_cast<int>(index));
          }
        }
        // Polygons need their vertices' positions; faces listed first wait for them.
        if (have_vertices) {
          appendPolygon(mesh, corners);
        } else {
          faces.add(corners);
        }
      }
    } else {
      for (std::uint64_t i = 0; i < element.count; ++i) {
        source.begin({element.name.c_str(), i, element.count});
        for (const Property& property : properties) skipProperty(source, property);
      }
    }
  }
}

}  // namespace

Mesh readPly(const std::string& path, std::string_view bytes) {
  TextCursor in(path, bytes);
  const Header header = readHeader(path, bytes, in);
  const Layout layout = findLayout(path, header);
  const std::size_t body = in.offset();
  const std::size_t bytes_left = bytes.size() - body;

  Mesh mesh;
  PolygonList faces;
  constexpr bool kBigHost = std::endian::native == std::endian::big;
  switch (header.encoding) {
    case Encoding::kAscii: {
      AsciiSource source(in);
      readBody(source, header, layout, bytes_left, mesh, faces);
      break;
    }
    case Encoding::kBinaryLittleEndian: {
      BinarySource<kBigHost> source(path, bytes, body);
      readBody(source, header, layout, bytes_left, mesh, faces);
      break;
    }
    case Encoding::kBinaryBigEndian: {
      BinarySource<!kBigHost> source(path, bytes, body);
      readBody(source, header, layout, bytes_left, mesh, faces);
      break;
    }
  }
  faces.triangulateInto(mesh);
  return mesh;
}

}  // namespace srps::modeling::detail
