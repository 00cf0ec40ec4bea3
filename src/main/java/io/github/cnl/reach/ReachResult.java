package io.github.cnl.reach;

import java.util.Arrays;

/**
 * What the closed loop did for one goal. Errors are distances to the (reachable) goal as fractions
 * of the reachable diameter, as the paper's E<sub>T</sub>.
 *
 * @param requested the goal as asked (a defensive copy)
 * @param goal the goal aimed at: the requested one, or the nearest reachable point when the
 *     requested one lies outside the reachable zone (a defensive copy)
 * @param projected whether the requested goal was outside the reachable zone and replaced by the
 *     nearest reachable point
 * @param startError the error of the stored situation the loop started from (never executed)
 * @param errors for each attempt k = 1..A, the error of the best posture executed in attempts
 *     1..k (the arm can return to it: its landing is known); after an early stop the last value
 *     repeats (a defensive copy)
 * @param landings the error of each execution's own landing, one per execution (a defensive copy)
 * @param executions how many postures were executed, between 1 and A
 * @param posture the best executed posture, radians (a defensive copy)
 * @param position where it landed (a defensive copy)
 */
public record ReachResult(double[] requested, double[] goal, boolean projected, double startError,
        double[] errors, double[] landings, int executions, double[] posture, double[] position) {

    /**
     * Copies the arrays and checks their lengths.
     *
     * @param requested the goal as asked (copied)
     * @param goal the goal aimed at (copied)
     * @param projected whether the goal was replaced by the nearest reachable point
     * @param startError the start's error
     * @param errors the best error after each attempt (copied)
     * @param landings each execution's error (copied)
     * @param executions how many postures were executed
     * @param posture the best executed posture (copied)
     * @param position where it landed (copied)
     * @throws IllegalArgumentException if {@code executions} is not in [1, errors.length] or
     *     {@code landings} does not hold one value per execution
     */
    public ReachResult {
        requested = requested.clone();
        goal = goal.clone();
        errors = errors.clone();
        landings = landings.clone();
        posture = posture.clone();
        position = position.clone();
        if (executions < 1 || executions > errors.length) {
            throw new IllegalArgumentException("executions must be in [1, " + errors.length + "], got " + executions);
        }
        if (landings.length != executions) {
            throw new IllegalArgumentException("landings must hold " + executions + " values, got " + landings.length);
        }
    }

    /** {@return a copy of the goal as asked} */
    @Override
    public double[] requested() {
        return requested.clone();
    }

    /** {@return a copy of the goal aimed at} */
    @Override
    public double[] goal() {
        return goal.clone();
    }

    /** {@return a copy of the best error after each attempt} */
    @Override
    public double[] errors() {
        return errors.clone();
    }

    /** {@return a copy of each execution's error} */
    @Override
    public double[] landings() {
        return landings.clone();
    }

    /** {@return a copy of the best executed posture} */
    @Override
    public double[] posture() {
        return posture.clone();
    }

    /** {@return a copy of where the best executed posture landed} */
    @Override
    public double[] position() {
        return position.clone();
    }

    /** {@return the number of attempts A the loop was allowed} */
    public int attempts() {
        return errors.length;
    }

    /**
     * {@return the error of the best posture executed in the first k attempts}
     *
     * @param k an attempt count in [1, A]
     * @throws IndexOutOfBoundsException if {@code k} is out of range
     */
    public double errorAfter(int k) {
        return errors[k - 1];
    }

    /** {@return the error at the end, after A attempts} */
    public double finalError() {
        return errors[errors.length - 1];
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof ReachResult r && projected == r.projected && executions == r.executions
                && Double.compare(startError, r.startError) == 0 && Arrays.equals(requested, r.requested)
                && Arrays.equals(goal, r.goal) && Arrays.equals(errors, r.errors)
                && Arrays.equals(landings, r.landings) && Arrays.equals(posture, r.posture)
                && Arrays.equals(position, r.position);
    }

    @Override
    public int hashCode() {
        int h = Arrays.hashCode(goal);
        h = 31 * h + Arrays.hashCode(errors);
        return 31 * h + executions;
    }

    @Override
    public String toString() {
        return "ReachResult[goal=" + Arrays.toString(goal) + ", projected=" + projected + ", startError=" + startError
                + ", errors=" + Arrays.toString(errors) + ", executions=" + executions + "]";
    }
}
