package io.github.cnl.figures;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;

/**
 * The argument checks the figure builders share: a positive finite number (a reach radius, a
 * scale), and points of two or three finite coordinates, copied. Each check throws at once, with a
 * message naming the argument and the value it got.
 */
final class FigureArguments {

    private static final String[] FORMS = {"{x, y}", "{x, y, z}"};

    private FigureArguments() {
    }

    /**
     * @param value the number
     * @param name its name in the message
     * @return {@code value}
     * @throws IllegalArgumentException "NAME must be finite and &gt; 0, got VALUE" if it is not
     */
    static double positive(double value, String name) {
        if (!(value > 0) || !Double.isFinite(value)) {
            throw new IllegalArgumentException(name + " must be finite and > 0, got " + value);
        }
        return value;
    }

    /**
     * @param p a point, {x, y} or {x, y, z}
     * @param dimension its number of coordinates, 2 or 3
     * @param what the point's name in the message
     * @return a copy of {@code p}
     * @throws NullPointerException (message {@code what}) if {@code p} is null
     * @throws IllegalArgumentException "WHAT must be {x, y} with finite numbers, got [...]" if it has
     *     another length or a coordinate that is not finite
     */
    static double[] point(double[] p, int dimension, String what) {
        Objects.requireNonNull(p, what);
        if (p.length != dimension || !Arrays.stream(p).allMatch(Double::isFinite)) {
            throw new IllegalArgumentException(what + " must be " + FORMS[dimension - 2]
                    + " with finite numbers, got " + Arrays.toString(p));
        }
        return p.clone();
    }

    /**
     * Checks every point, then adds a copy of each to {@code into}, in order: a refused list adds
     * nothing.
     *
     * @param points the points (message "points" if null)
     * @param dimension their number of coordinates, 2 or 3
     * @param what the points' name in the message, followed by a point's index
     * @param into where the copies go
     * @throws IllegalArgumentException as {@link #point}, for the first point that is not one
     */
    static void addPoints(List<double[]> points, int dimension, String what, List<double[]> into) {
        Objects.requireNonNull(points, "points");
        List<double[]> copies = new ArrayList<>(points.size());
        for (int i = 0; i < points.size(); i++) {
            copies.add(point(points.get(i), dimension, what + " " + i));
        }
        into.addAll(copies);
    }
}
