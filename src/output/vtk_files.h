// VTK XML files, which ParaView and VTK's readers open: an unstructured grid
// (.vtu) and a collection of them over time (.pvd). Points and data are
// Float64, the cells Int64 (connectivity, offsets) and UInt8 (types), all
// base64-encoded inline, so that the file stays valid XML and holds every
// double as computed; field data is ASCII. The format: VTK's "VTK File
// Formats" (XML).
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace tb {

// VTK's cell types, those the bridge and the train are drawn with.
enum class VtkCell : std::uint8_t { Vertex = 1, Line = 3, PolyLine = 4, Quad = 9, Hexahedron = 12 };

struct VtkGrid {
    std::vector<Eigen::Vector3d> points;
    struct Cell {
        VtkCell type;
        std::vector<int> points;  // in VTK's order for the type
    };
    std::vector<Cell> cells;
    struct Array {
        std::string name;
        int components = 1;
        Eigen::MatrixXd values;  // components x tuples (points or cells)
    };
    std::vector<Array> point_data, cell_data;
    // Field data: numbers and strings that belong to the whole grid (a mode's frequency and label).
    std::vector<std::pair<std::string, std::vector<double>>> field_numbers;
    std::vector<std::pair<std::string, std::vector<std::string>>> field_strings;

    int addPoint(const Eigen::Vector3d& p) {
        points.push_back(p);
        return static_cast<int>(points.size()) - 1;
    }
};

// Throws std::logic_error for an array whose size is not its points' or cells'.
void writeVtu(std::ostream& out, const VtkGrid& grid);

// A collection: each file (relative to the .pvd) at its time step.
void writePvd(std::ostream& out, const std::vector<std::pair<double, std::string>>& steps);

}  // namespace tb
