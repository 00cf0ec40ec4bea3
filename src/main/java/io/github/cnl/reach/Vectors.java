package io.github.cnl.reach;

import java.util.Objects;

/** Argument checks shared by the reaching classes: the messages name the argument. */
final class Vectors {

    private Vectors() {
    }

    /**
     * @param v a vector
     * @param length the length it must have
     * @param name its name in messages
     * @throws IllegalArgumentException if {@code v} has another length or a value that is not finite
     */
    static void check(double[] v, int length, String name) {
        Objects.requireNonNull(v, name);
        if (v.length != length) {
            throw new IllegalArgumentException(name + " must hold " + length + " values, got " + v.length);
        }
        for (int i = 0; i < length; i++) {
            if (!Double.isFinite(v[i])) {
                throw new IllegalArgumentException(name + "[" + i + "] must be finite, got " + v[i]);
            }
        }
    }

    /**
     * @param a a vector
     * @param b a vector of the same length
     * @return the Euclidean distance between them
     */
    static double distance(double[] a, double[] b) {
        double s = 0;
        for (int i = 0; i < a.length; i++) {
            double d = a[i] - b[i];
            s += d * d;
        }
        return Math.sqrt(s);
    }

    /**
     * @param v a vector
     * @return its Euclidean norm
     */
    static double norm(double[] v) {
        double s = 0;
        for (double x : v) {
            s += x * x;
        }
        return Math.sqrt(s);
    }
}
