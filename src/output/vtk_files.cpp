#include "output/vtk_files.h"

#include <iomanip>
#include <stdexcept>
#include <tuple>

namespace tb {
namespace {

// Base64 (RFC 4648) of the bytes, as VTK's readers decode inline binary.
class Base64Writer {
public:
    explicit Base64Writer(std::ostream& out) : out_(out) {}
    void write(const void* data, std::size_t size) {
        const auto* bytes = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < size; ++i) {
            group_[filled_++] = bytes[i];
            if (filled_ == 3) flush();
        }
    }
    void finish() {
        if (filled_ > 0) flush();
    }

private:
    void flush() {
        static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        const unsigned v = group_[0] << 16 | (filled_ > 1 ? group_[1] << 8 : 0) | (filled_ > 2 ? group_[2] : 0);
        out_ << kAlphabet[v >> 18 & 63] << kAlphabet[v >> 12 & 63] << (filled_ > 1 ? kAlphabet[v >> 6 & 63] : '=')
             << (filled_ > 2 ? kAlphabet[v & 63] : '=');
        filled_ = 0;
        group_[0] = group_[1] = group_[2] = 0;
    }
    std::ostream& out_;
    unsigned char group_[3] = {0, 0, 0};
    int filled_ = 0;
};

// One DataArray: the byte count (header_type UInt64) and the values, in one base64 stream.
template <class T>
void writeDataArray(std::ostream& out, const char* type, const std::string& name, int components,
                    const std::vector<T>& values) {
    out << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\"" << components
        << "\" format=\"binary\">\n";
    Base64Writer b64(out);
    const std::uint64_t bytes = values.size() * sizeof(T);
    b64.write(&bytes, sizeof bytes);
    b64.write(values.data(), bytes);
    b64.finish();
    out << "\n</DataArray>\n";
}

std::vector<double> flatten(const VtkGrid::Array& a, std::size_t tuples, const char* of) {
    if (a.values.rows() != a.components || static_cast<std::size_t>(a.values.cols()) != tuples)
        throw std::logic_error("writeVtu: array " + a.name + " is " + std::to_string(a.values.rows()) + " x " +
                               std::to_string(a.values.cols()) + ", not " + std::to_string(a.components) + " x " +
                               std::to_string(tuples) + " " + of);
    return std::vector<double>(a.values.data(), a.values.data() + a.values.size());  // column-major: tuple by tuple
}

// XML's five special characters, for names and labels.
std::string escape(const std::string& s) {
    std::string e;
    for (char c : s) {
        switch (c) {
        case '&': e += "&amp;"; break;
        case '<': e += "&lt;"; break;
        case '>': e += "&gt;"; break;
        case '"': e += "&quot;"; break;
        case '\'': e += "&apos;"; break;
        default: e += c;
        }
    }
    return e;
}

}  // namespace

void writeVtu(std::ostream& out, const VtkGrid& g) {
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        << "<UnstructuredGrid>\n";
    if (!g.field_numbers.empty() || !g.field_strings.empty()) {
        out << "<FieldData>\n" << std::setprecision(17);
        for (const auto& [name, values] : g.field_numbers) {
            out << "<DataArray type=\"Float64\" Name=\"" << escape(name) << "\" NumberOfTuples=\"" << values.size()
                << "\" format=\"ascii\">\n";
            for (double v : values) out << v << "\n";
            out << "</DataArray>\n";
        }
        // Strings as VTK writes them in ASCII: each character's code, then a 0.
        for (const auto& [name, values] : g.field_strings) {
            out << "<Array type=\"String\" Name=\"" << escape(name) << "\" NumberOfTuples=\"" << values.size()
                << "\" format=\"ascii\">\n";
            for (const std::string& v : values) {
                for (unsigned char c : v) out << static_cast<int>(c) << " ";
                out << "0\n";
            }
            out << "</Array>\n";
        }
        out << "</FieldData>\n";
    }
    out << "<Piece NumberOfPoints=\"" << g.points.size() << "\" NumberOfCells=\"" << g.cells.size() << "\">\n";
    out << "<Points>\n";
    std::vector<double> xyz;
    for (const Eigen::Vector3d& p : g.points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    writeDataArray(out, "Float64", "Points", 3, xyz);
    out << "</Points>\n<Cells>\n";
    std::vector<std::int64_t> connectivity, offsets;
    std::vector<std::uint8_t> types;
    for (const VtkGrid::Cell& c : g.cells) {
        for (int p : c.points) {
            if (p < 0 || static_cast<std::size_t>(p) >= g.points.size())
                throw std::logic_error("writeVtu: a cell's point " + std::to_string(p) + " of " +
                                       std::to_string(g.points.size()));
            connectivity.push_back(p);
        }
        offsets.push_back(connectivity.size());
        types.push_back(static_cast<std::uint8_t>(c.type));
    }
    writeDataArray(out, "Int64", "connectivity", 1, connectivity);
    writeDataArray(out, "Int64", "offsets", 1, offsets);
    writeDataArray(out, "UInt8", "types", 1, types);
    out << "</Cells>\n";
    for (const auto& [tag, arrays, tuples] :
         {std::tuple{"PointData", &g.point_data, g.points.size()}, std::tuple{"CellData", &g.cell_data, g.cells.size()}}) {
        if (arrays->empty()) continue;
        out << "<" << tag << ">\n";
        for (const VtkGrid::Array& a : *arrays)
            writeDataArray(out, "Float64", escape(a.name), a.components, flatten(a, tuples, tag));
        out << "</" << tag << ">\n";
    }
    out << "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

void writePvd(std::ostream& out, const std::vector<std::pair<double, std::string>>& steps) {
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
        << "<Collection>\n"
        << std::setprecision(17);
    for (const auto& [t, file] : steps)
        out << "<DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << escape(file) << "\"/>\n";
    out << "</Collection>\n</VTKFile>\n";
}

}  // namespace tb
