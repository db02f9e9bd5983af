#include "python/python_values.h"

#include "io/input_error.h"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>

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

py::dict toPython(const std::vector<Series>& series) {
    py::dict d;
    for (const Series& s : series) d[py::str(s.column)] = py::array_t<double>(s.values.size(), s.values.data());
    return d;
}

}  // namespace tb::python
