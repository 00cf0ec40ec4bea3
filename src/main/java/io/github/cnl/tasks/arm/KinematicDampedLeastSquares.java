package io.github.cnl.tasks.arm;

import java.util.Objects;
import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.CommonOps_DDRM;

/**
 * Damped least squares (Levenberg-Marquardt) on any arm's exact forward model and Jacobian
 * ({@link ArmKinematics}), the reference of a comparison on the spatial arm or a robot's chain: the
 * same search as the planar {@link DampedLeastSquaresInverseModel}, in d task dimensions, beside it
 * with the other inverse solvers of the arms. Each trial
 * solves {@code (J Jᵀ + λ² I) y = e} and tries {@code θ + Jᵀ y}; a trial that lowers {@code |e|} is
 * kept and divides λ by {@value #DAMPING_FACTOR}, otherwise λ is multiplied by it. λ is a length
 * starting at {@value #INITIAL_DAMPING} of the arm's length; the search stops within
 * {@value #TOLERANCE} of the reach diameter, after {@value #MAX_ITERATIONS} trials, or when λ has
 * grown past {@code 1e8} arm lengths. An arm with joint limits ({@link ArmKinematics#limits()}, a
 * robot read from URDF) is searched within them: the start is brought into the limits, and each
 * trial step is solved by an active set (a joint the step would take out of its range is fixed at the
 * bound it crosses and the step solved again over the others), so that every posture tried lies
 * within the limits. Immutable.
 */
public final class KinematicDampedLeastSquares {

    /** The method's name in {@code compare.csv}. */
    public static final String NAME = "damped-least-squares";
    /** Trial steps per goal at most. */
    public static final int MAX_ITERATIONS = 100;
    /** The distance at which the search stops, a fraction of the reach diameter. */
    public static final double TOLERANCE = 1e-9;
    /** The initial damping, a fraction of the arm's length. */
    public static final double INITIAL_DAMPING = 1e-2;
    /** The factor by which λ shrinks after a kept trial and grows after a refused one. */
    public static final double DAMPING_FACTOR = 10;
    private static final double MIN_DAMPING = 1e-12;
    private static final double MAX_DAMPING = 1e8;

    private final ArmKinematics arm;
    private final double tolerance;
    private final JointLimits limits;

    /**
     * A search on the arm's exact model, within its joint limits where it has some.
     *
     * @param arm the arm whose exact model the search uses
     * @param diameter the diameter of its reachable region, finite and &gt; 0
     * @throws IllegalArgumentException if the diameter is out of range
     */
    public KinematicDampedLeastSquares(ArmKinematics arm, double diameter) {
        this.arm = Objects.requireNonNull(arm, "arm");
        if (!(diameter > 0) || !Double.isFinite(diameter)) {
            throw new IllegalArgumentException("diameter must be finite and > 0, got " + diameter);
        }
        this.tolerance = TOLERANCE * diameter;
        this.limits = arm.limits().orElse(null);
    }

    /**
     * Searches a posture reaching a goal.
     *
     * @param start the starting posture, {@code arm.joints()} finite angles in radians (not modified)
     * @param goal the point to reach, {@code arm.taskDimension()} coordinates (not modified)
     * @return the posture found, a new array
     * @throws IllegalArgumentException if an array has the wrong length
     */
    public double[] solve(double[] start, double[] goal) {
        int d = arm.taskDimension();
        int n = arm.joints();
        if (start.length != n || goal.length != d) {
            throw new IllegalArgumentException("start must hold " + n + " angles and goal " + d
                    + " coordinates, got " + start.length + " and " + goal.length);
        }
        double[] theta = limits == null ? start.clone() : limits.clamp(start);
        double[] e = residual(theta, goal);
        double distance = norm(e);
        DMatrixRMaj jacobian = new DMatrixRMaj(arm.jacobian(theta));
        DMatrixRMaj normal = new DMatrixRMaj(d, d);
        DMatrixRMaj y = new DMatrixRMaj(d, 1);
        DMatrixRMaj step = new DMatrixRMaj(n, 1);
        double total = arm.totalLength();
        double lambda = INITIAL_DAMPING * total;
        int iterations = 0;
        while (distance > tolerance && iterations < MAX_ITERATIONS && lambda <= MAX_DAMPING * total) {
            iterations++;
            CommonOps_DDRM.multTransB(jacobian, jacobian, normal);
            for (int i = 0; i < d; i++) {
                normal.add(i, i, lambda * lambda);
            }
            double[] trial = limits != null ? stepWithin(jacobian, e, lambda, theta)
                    : CommonOps_DDRM.solve(normal, new DMatrixRMaj(d, 1, true, e), y) ? new double[n] : null;
            if (trial != null) {
                if (limits == null) {
                    CommonOps_DDRM.multTransA(jacobian, y, step);
                    for (int k = 0; k < n; k++) {
                        trial[k] = theta[k] + step.get(k, 0);
                    }
                }
                double[] te = residual(trial, goal);
                double trialDistance = norm(te);
                if (trialDistance < distance) {
                    theta = trial;
                    e = te;
                    distance = trialDistance;
                    jacobian = new DMatrixRMaj(arm.jacobian(theta));
                    lambda = Math.max(lambda / DAMPING_FACTOR, MIN_DAMPING * total);
                    continue;
                }
            }
            lambda *= DAMPING_FACTOR;
        }
        return theta;
    }

    /**
     * The damped step within the limits, by an active set: solve, fix every joint that would leave
     * its range at the bound it crosses (its move taken off the error, its column out of J), solve
     * again, at most n rounds.
     *
     * @return the trial posture, within the limits, or null if a system was singular
     */
    private double[] stepWithin(DMatrixRMaj jacobian, double[] error, double lambda, double[] theta) {
        int d = arm.taskDimension();
        int n = arm.joints();
        DMatrixRMaj free = jacobian.copy();
        double[] rest = error.clone();
        double[] trial = new double[n];
        boolean[] fixed = new boolean[n];
        DMatrixRMaj normal = new DMatrixRMaj(d, d);
        DMatrixRMaj y = new DMatrixRMaj(d, 1);
        DMatrixRMaj step = new DMatrixRMaj(n, 1);
        for (int round = 0; round < n; round++) {
            CommonOps_DDRM.multTransB(free, free, normal);
            for (int i = 0; i < d; i++) {
                normal.add(i, i, lambda * lambda);
            }
            if (!CommonOps_DDRM.solve(normal, new DMatrixRMaj(d, 1, true, rest), y)) {
                return null;
            }
            CommonOps_DDRM.multTransA(free, y, step);
            boolean left = false;
            for (int k = 0; k < n; k++) {
                if (fixed[k]) {
                    continue;
                }
                double to = theta[k] + step.get(k, 0);
                trial[k] = to;
                if (to > limits.upper(k) || to < limits.lower(k)) {
                    double bound = to > limits.upper(k) ? limits.upper(k) : limits.lower(k);
                    fixed[k] = true;
                    trial[k] = bound;
                    for (int i = 0; i < d; i++) {
                        rest[i] -= jacobian.get(i, k) * (bound - theta[k]);
                        free.set(i, k, 0);
                    }
                    left = true;
                }
            }
            if (!left) {
                break;
            }
        }
        return limits.clamp(trial);
    }

    private double[] residual(double[] theta, double[] goal) {
        double[] p = arm.position(theta);
        double[] e = new double[goal.length];
        for (int i = 0; i < e.length; i++) {
            e[i] = goal[i] - p[i];
        }
        return e;
    }

    /**
     * {@return the Euclidean distance between two points}
     *
     * @param a a point
     * @param b a point of the same dimension
     */
    public static double distance(double[] a, double[] b) {
        double s = 0;
        for (int i = 0; i < a.length; i++) {
            double t = a[i] - b[i];
            s += t * t;
        }
        return Math.sqrt(s);
    }

    private static double norm(double[] v) {
        double s = 0;
        for (double x : v) {
            s += x * x;
        }
        return Math.sqrt(s);
    }
}
