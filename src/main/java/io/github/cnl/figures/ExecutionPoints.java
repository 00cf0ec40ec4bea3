package io.github.cnl.figures;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.function.ToDoubleFunction;

/**
 * A comparison's rows grouped for a figure against the executions per goal ({@code attempts.png},
 * {@code solved.png}): one line per method (in the figures' order) and group (an arm's joints or a
 * learning-situation count, increasing), holding its values by attempt count k (0 for a method that
 * does not execute), each placed on the {@link ExecutionsAxis} of the groups and of the methods
 * drawn at 0. Lines without a row are left out.
 */
final class ExecutionPoints {

    /**
     * One line of the figure.
     *
     * @param method the method
     * @param group its group's value
     * @param byAttempts the values of its rows by attempt count, k increasing
     */
    record Line(String method, double group, Map<Integer, List<Double>> byAttempts) {
    }

    private final List<String> methods;
    private final List<Double> groups;
    private final List<Line> lines;
    private final List<String> atZero;
    private final ExecutionsAxis layout;

    private ExecutionPoints(List<String> methods, List<Double> groups, List<Line> lines) {
        this.methods = methods;
        this.groups = groups;
        this.lines = lines;
        this.atZero = methods.stream().filter(m -> lines.stream().anyMatch(l -> l.method().equals(m)
                && l.byAttempts().containsKey(0))).toList();
        this.layout = new ExecutionsAxis(groups.size(), atZero.size());
    }

    /**
     * {@return the rows grouped}
     *
     * @param rows a comparison's rows
     * @param group the value that makes a row's group
     * @param value the value a row gives its line at its attempt count
     */
    static ExecutionPoints of(List<ComparisonRow> rows, ToDoubleFunction<ComparisonRow> group,
            ToDoubleFunction<ComparisonRow> value) {
        TreeSet<Double> groupSet = new TreeSet<>();
        rows.forEach(r -> groupSet.add(group.applyAsDouble(r)));
        List<String> methods = methodOrder(rows);
        List<Double> groups = List.copyOf(groupSet);
        Map<String, Map<Double, Map<Integer, List<Double>>>> values = new LinkedHashMap<>();
        for (ComparisonRow r : rows) {
            values.computeIfAbsent(r.method(), m -> new TreeMap<>())
                    .computeIfAbsent(group.applyAsDouble(r), g -> new TreeMap<>())
                    .computeIfAbsent(r.attempts(), k -> new ArrayList<>()).add(value.applyAsDouble(r));
        }
        List<Line> lines = new ArrayList<>();
        for (String method : methods) {
            for (double g : groups) {
                Map<Integer, List<Double>> byAttempts = values.get(method).get(g);
                if (byAttempts != null) {
                    lines.add(new Line(method, g, byAttempts));
                }
            }
        }
        return new ExecutionPoints(methods, groups, List.copyOf(lines));
    }

    /**
     * {@return the rows' methods, in the figures' order ({@link ComparisonFigure.Line#ORDER})}
     *
     * @param rows a comparison's rows
     */
    static List<String> methodOrder(List<ComparisonRow> rows) {
        TreeSet<String> methods = new TreeSet<>((a, b) -> ComparisonFigure.Line.ORDER.compare(
                new ComparisonFigure.Line(a, 0), new ComparisonFigure.Line(b, 0)));
        rows.forEach(r -> methods.add(r.method()));
        return List.copyOf(methods);
    }

    /** {@return the methods, in the figures' order} */
    List<String> methods() {
        return methods;
    }

    /** {@return the groups' values, increasing} */
    List<Double> groups() {
        return groups;
    }

    /** {@return the lines, by method then group} */
    List<Line> lines() {
        return lines;
    }

    /** {@return the layout of the points} */
    ExecutionsAxis layout() {
        return layout;
    }

    /**
     * {@return where a line's point at an attempt count goes on the x axis}
     *
     * @param line one of the lines
     * @param attempts one of its attempt counts
     */
    double x(Line line, int attempts) {
        int group = groups.indexOf(line.group());
        return attempts == 0 ? layout.atZero(atZero.indexOf(line.method()), group) : layout.atK(attempts, group);
    }
}
