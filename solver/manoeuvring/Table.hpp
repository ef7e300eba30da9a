#pragma once
// Tabulated curves of the manoeuvring model: CL(α), CD(α), KT(J), r(x) (linear in one
// variable) and T(n, u) (bilinear). Outside the tabulated range a curve holds its end
// value: a propeller or fin table measured over a range says nothing beyond it, and a
// held value keeps a manoeuvre that briefly leaves the range bounded.

#include <vector>

namespace freerun::manoeuvring {

class Table1D {
public:
    Table1D() = default;
    /// Abscissae strictly increasing, at least two points; else ManoeuvringError naming
    /// `what` (the deck key).
    Table1D(std::vector<double> x, std::vector<double> y, const char* what = "table");
    double operator()(double x) const;
    bool empty() const { return x_.empty(); }
    const std::vector<double>& x() const { return x_; }
    const std::vector<double>& y() const { return y_; }

private:
    std::vector<double> x_, y_;
};

class Table2D {
public:
    Table2D() = default;
    /// values[i][j] at (x[i], y[j]); both axes strictly increasing, at least two points.
    Table2D(std::vector<double> x, std::vector<double> y, std::vector<std::vector<double>> values,
            const char* what = "table");
    double operator()(double x, double y) const;
    bool empty() const { return x_.empty(); }
    /// The last point of the first axis (beyond it the table holds its edge values).
    double xMax() const { return x_.back(); }

private:
    std::vector<double> x_, y_;
    std::vector<std::vector<double>> v_;
};

} // namespace freerun::manoeuvring
