package io.github.cnl.studies;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.tasks.EpisodeOutcome;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;

/**
 * A learning episode in detail, for pictures: its outcome, the trained learner, the arm, where
 * the end effector was in each training posture, the goals asked for and the postures the learner
 * answered with (in radians, one per goal, in the same order).
 *
 * <p>The learner is the live object the episode trained; exploiting it does not change it.
 *
 * @param outcome the episode's outcome, that of its task-generic episode
 * @param learner the trained learner
 * @param arm the arm of the episode
 * @param trainingEndPoints the end point of each training posture, in training order (copied)
 * @param goals the goals, in exploitation order (copied)
 * @param reachedPostures the posture answered for each goal, in radians (deep-copied)
 */
public record EpisodeRun(
        EpisodeOutcome outcome,
        ContextLearner learner,
        PlanarArm arm,
        List<Point2> trainingEndPoints,
        List<Point2> goals,
        List<double[]> reachedPostures) {

    /**
     * Copies the lists and the postures.
     *
     * @param outcome the episode's outcome, that of its task-generic episode
     * @param learner the trained learner
     * @param arm the arm of the episode
     * @param trainingEndPoints the end point of each training posture, in training order (copied)
     * @param goals the goals, in exploitation order (copied)
     * @param reachedPostures the posture answered for each goal, in radians (deep-copied)
     * @throws IllegalArgumentException if there are not as many postures as goals
     */
    public EpisodeRun {
        Objects.requireNonNull(outcome, "outcome");
        Objects.requireNonNull(learner, "learner");
        Objects.requireNonNull(arm, "arm");
        trainingEndPoints = List.copyOf(trainingEndPoints);
        goals = List.copyOf(goals);
        reachedPostures = deepCopy(reachedPostures);
        if (reachedPostures.size() != goals.size()) {
            throw new IllegalArgumentException("reachedPostures must hold one posture per goal ("
                    + goals.size() + "), got " + reachedPostures.size());
        }
    }

    /** {@return a copy of the postures answered for the goals, in radians} */
    @Override
    public List<double[]> reachedPostures() {
        return deepCopy(reachedPostures);
    }

    /** {@return where the end effector went for each goal, in exploitation order} */
    public List<Point2> reachedPoints() {
        List<Point2> points = new ArrayList<>(reachedPostures.size());
        for (double[] posture : reachedPostures) {
            points.add(arm.endEffector(posture));
        }
        return List.copyOf(points);
    }

    private static List<double[]> deepCopy(List<double[]> postures) {
        List<double[]> copy = new ArrayList<>(postures.size());
        for (double[] posture : postures) {
            copy.add(posture.clone());
        }
        return List.copyOf(copy);
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof EpisodeRun r) || reachedPostures.size() != r.reachedPostures.size()) {
            return false;
        }
        for (int i = 0; i < reachedPostures.size(); i++) {
            if (!Arrays.equals(reachedPostures.get(i), r.reachedPostures.get(i))) {
                return false;
            }
        }
        return outcome.equals(r.outcome) && learner == r.learner && arm.equals(r.arm)
                && trainingEndPoints.equals(r.trainingEndPoints) && goals.equals(r.goals);
    }

    @Override
    public int hashCode() {
        int h = Objects.hash(outcome, System.identityHashCode(learner), arm, trainingEndPoints, goals);
        for (double[] posture : reachedPostures) {
            h = 31 * h + Arrays.hashCode(posture);
        }
        return h;
    }

    @Override
    public String toString() {
        return "EpisodeRun[outcome=" + outcome + ", arm=" + arm + ", trainingEndPoints="
                + trainingEndPoints.size() + " points, goals=" + goals.size() + " points]";
    }
}
