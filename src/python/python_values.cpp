#include "python/python_values.h"

#include "io/input_error.h"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace py = pybind11;

namespace tb::python {
namespace {

toml::array toTomlArray(const py::handle& list, const std::string& source, const std::string& key);
toml::table toTomlTable(const py::dict& d, const std::string& source, const std::string& prefix);

// One value; the key names it in errors ("output.points[2]").
template <class Insert>
void insertTomlValue(const py::handle& v, const std::string& source, const std::string& key, Insert&& insert) {
    // bool before int: Python's bool is an int.
    if (py::isinstance<py::bool_>(v)) return insert(v.cast<bool>());
    // numpy's integers are no Python int, but have __index__.
    if (py::isinstance<py::int_>(v) || (!py::isinstance<py::float_>(v) && py::hasattr(v, "__index__"))) {
        try {
            return insert(py::int_(py::reinterpret_borrow<py::object>(v)).cast<int64_t>());
        } catch (const py::cast_error&) {
            throw InputError(source, 0, key + ": an integer beyond 64 bits");
        }
    }
    if (py::isinstance<py::float_>(v)) return insert(v.cast<double>());
    if (py::isinstance<py::str>(v)) return insert(v.cast<std::string>());
    if (py::isinstance<py::dict>(v)) return insert(toTomlTable(v.cast<py::dict>(), source, key + "."));
    if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) return insert(toTomlArray(v, source, key));
    if (py::hasattr(v, "__float__")) return insert(py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>());  // numpy's float32
    throw InputError(source, 0, key + ": a value of type " + py::str(v.get_type().attr("__name__")).cast<std::string>() +
                                    "; expected a number, a string, a boolean, a list or a dict");
}

toml::array toTomlArray(const py::handle& list, const std::string& source, const std::string& key) {
    toml::array a;
    int i = 0;
    for (const py::handle& item : list) {
        insertTomlValue(item, source, key + "[" + std::to_string(i++) + "]",
                        [&](auto&& value) { a.push_back(std::forward<decltype(value)>(value)); });
    }
    return a;
}

// prefix: the keys of the tables it is in, "output." for [output].
toml::table toTomlTable(const py::dict& d, const std::string& source, const std::string& prefix) {
    toml::table t;
    for (const auto& [k, v] : d) {
        if (!py::isinstance<py::str>(k))
            throw InputError(source, 0, prefix + py::repr(k).cast<std::string>() + ": a key that is no string");
        const std::string key = k.cast<std::string>();
        insertTomlValue(v, source, prefix + key,
                        [&](auto&& value) { t.insert_or_assign(key, std::forward<decltype(value)>(value)); });
    }
    return t;
}

}  // namespace

py::object toPython(const nlohmann::json& j) {
    switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
        py::list l;
        for (const nlohmann::json& e : j) l.append(toPython(e));
        return std::move(l);
    }
    case nlohmann::json::value_t::object: {
        py::dict d;
        for (const auto& [k, v] : j.items()) d[py::str(k)] = toPython(v);
        return std::move(d);
    }
    default: throw std::logic_error("toPython: a JSON value of no Python type");
    }
}

py::object toPython(const toml::table& t) {
    // A scenario holds numbers, strings, booleans, arrays and tables, all of which JSON has.
    std::ostringstream text;
    text << toml::json_formatter(t);
    return toPython(nlohmann::json::parse(text.str()));
}

toml::table toTomlTable(const py::dict& d, const std::string& source) { return toTomlTable(d, source, ""); }

toml::table mergeTables(toml::table base, const toml::table& changes) {
    for (const auto& [key, value] : changes) {
        toml::table* into = base[key.str()].as_table();
        if (into && value.is_table())
            *into = mergeTables(*into, *value.as_table());
        else
            base.insert_or_assign(key, value);
    }
    return base;
}

ArrayRecords toRecords(const py::object& records, const py::object& channels, const std::string& source) {
    ArrayRecords out;
    std::vector<Eigen::VectorXd> columns;
    if (py::isinstance<py::dict>(records)) {
        if (!channels.is_none()) throw InputError(source, 0, "channels: give them for a 2-D array, not with a dict");
        for (const auto& [name, values] : records.cast<py::dict>()) {
            out.channels.push_back(py::str(name).cast<std::string>());
            const auto a = py::array_t<double, py::array::forcecast>::ensure(values);
            if (!a || a.ndim() != 1)
                throw InputError(source, 0, "channel '" + out.channels.back() + "': expected a 1-D array of numbers");
            columns.push_back(a.cast<Eigen::VectorXd>());
        }
    } else {
        const auto a = py::array_t<double, py::array::forcecast>::ensure(records);
        if (!a || a.ndim() != 2) throw InputError(source, 0, "expected a dict of 1-D arrays or a 2-D array (samples x channels)");
        if (channels.is_none()) throw InputError(source, 0, "channels: a 2-D array needs its columns' names");
        try {
            if (py::isinstance<py::str>(channels)) throw py::cast_error();
            out.channels = channels.cast<std::vector<std::string>>();
        } catch (const py::cast_error&) {
            throw InputError(source, 0, "channels: expected a list of names");
        }
        if (static_cast<py::ssize_t>(out.channels.size()) != a.shape(1))
            throw InputError(source, 0, std::to_string(out.channels.size()) + " channel names for " +
                                            std::to_string(a.shape(1)) + " columns");
        const Eigen::MatrixXd m = a.cast<Eigen::MatrixXd>();
        for (int c = 0; c < m.cols(); ++c) columns.push_back(m.col(c));
    }
    if (columns.empty()) throw InputError(source, 0, "no channel");
    out.data.resize(columns.size(), columns.front().size());
    for (size_t c = 0; c < columns.size(); ++c) {
        const std::string& name = out.channels[c];
        if (std::count(out.channels.begin(), out.channels.end(), name) > 1)
            throw InputError(source, 0, "channel '" + name + "' given twice");
        if (columns[c].size() != out.data.cols())
            throw InputError(source, 0, "channel '" + name + "' has " + std::to_string(columns[c].size()) +
                                            " samples, the first " + std::to_string(out.data.cols()));
        for (int k = 0; k < columns[c].size(); ++k)
            if (!std::isfinite(columns[c][k]))
                throw InputError(source, 0, "channel '" + name + "', sample " + std::to_string(k) + ": not a finite number");
        out.data.row(c) = columns[c].transpose();
    }
    if (out.data.cols() < 2) throw InputError(source, 0, "fewer than two samples");
    return out;
}

py::dict toPython(const std::vector<Series>& series) {
    py::dict d;
    for (const Series& s : series) d[py::str(s.column)] = py::array_t<double>(s.values.size(), s.values.data());
    return d;
}

}  // namespace tb::python
