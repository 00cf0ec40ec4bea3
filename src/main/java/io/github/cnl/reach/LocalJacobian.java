package io.github.cnl.reach;

import java.util.Arrays;

/**
 * The Jacobian of an arm's position at a posture, as a provider knows it, and how far from that
 * posture what it was made of reaches.
 *
 * @param matrix the d × n matrix, row i column j being ∂x<sub>i</sub>/∂θ<sub>j</sub> in length
 *     units per radian (a defensive copy)
 * @param support the joint-space radius, in radians, of the data the matrix was made of: 0 for a
 *     Jacobian of a model that holds over the whole joint space (the exact one, or a chain's
 *     structure that explains every stored situation: as if made of infinitely dense data), else
 *     the distance to the farthest situation or context the fit used
 */
public record LocalJacobian(double[][] matrix, double support) {

    /**
     * Copies and validates the matrix.
     *
     * @param matrix the d × n matrix, d &ge; 1, n &ge; 1, all rows of the same length and every
     *     value finite (copied)
     * @param support the radius of the data, finite and &ge; 0
     * @throws IllegalArgumentException if the matrix is empty, ragged or not finite, or the support
     *     is negative or not finite
     */
    public LocalJacobian {
        if (matrix == null || matrix.length == 0 || matrix[0] == null || matrix[0].length == 0) {
            throw new IllegalArgumentException("matrix must have >= 1 row and >= 1 column");
        }
        double[][] copy = new double[matrix.length][];
        for (int i = 0; i < matrix.length; i++) {
            if (matrix[i] == null || matrix[i].length != matrix[0].length) {
                throw new IllegalArgumentException("matrix row " + i + " must hold " + matrix[0].length + " values");
            }
            copy[i] = matrix[i].clone();
            for (int j = 0; j < copy[i].length; j++) {
                if (!Double.isFinite(copy[i][j])) {
                    throw new IllegalArgumentException("matrix[" + i + "][" + j + "] must be finite, got " + copy[i][j]);
                }
            }
        }
        if (!(support >= 0) || !Double.isFinite(support)) {
            throw new IllegalArgumentException("support must be finite and >= 0, got " + support);
        }
        matrix = copy;
    }

    /** {@return a copy of the d × n matrix} */
    @Override
    public double[][] matrix() {
        double[][] copy = new double[matrix.length][];
        for (int i = 0; i < matrix.length; i++) {
            copy[i] = matrix[i].clone();
        }
        return copy;
    }

    /** {@return the number of task coordinates d (rows)} */
    public int taskDimension() {
        return matrix.length;
    }

    /** {@return the number of joints n (columns)} */
    public int joints() {
        return matrix[0].length;
    }

    /**
     * {@return ∂x<sub>i</sub>/∂θ<sub>j</sub>}
     *
     * @param i a row in [0, d)
     * @param j a column in [0, n)
     */
    public double get(int i, int j) {
        return matrix[i][j];
    }

    /** @return the matrix itself, for the package's computations (not to be modified) */
    double[][] view() {
        return matrix;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof LocalJacobian l && Arrays.deepEquals(matrix, l.matrix)
                && Double.compare(support, l.support) == 0;
    }

    @Override
    public int hashCode() {
        return 31 * Arrays.deepHashCode(matrix) + Double.hashCode(support);
    }

    @Override
    public String toString() {
        return "LocalJacobian[matrix=" + Arrays.deepToString(matrix) + ", support=" + support + "]";
    }
}
