package io.github.cnl.tasks.arm;

import io.github.cnl.core.SeededRandom;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * The data of one experience of a comparison, shared by every method: the training postures and
 * the goals. Both come from the experience seed by the streams of {@link LearningExperience}: the
 * postures from {@code derive(seed, 1)} ({@link TrainingSet#forExperience}), the goals from
 * {@code derive(seed, 2)}, drawn by {@link ReachableZone#sample} one after the other.
 *
 * @param episode the experience's index within its number of joints, from 0
 * @param seed the experience's seed
 * @param training the training postures and their end points
 * @param goals the goals, at least one (an unmodifiable copy)
 */
public record ComparisonExperience(int episode, long seed, TrainingSet training, List<Point2> goals) {

    /**
     * Checks and copies.
     *
     * @param episode the experience's index within its number of joints, from 0
     * @param seed the experience's seed
     * @param training the training postures and their end points
     * @param goals the goals, at least one (copied)
     * @throws IllegalArgumentException if episode &lt; 0 or there is no goal
     */
    public ComparisonExperience {
        if (episode < 0) {
            throw new IllegalArgumentException("episode must be >= 0, got " + episode);
        }
        Objects.requireNonNull(training, "training");
        goals = List.copyOf(goals);
        if (goals.isEmpty()) {
            throw new IllegalArgumentException("goals must hold >= 1 goal, got 0");
        }
    }

    /**
     * The experience of the given seed.
     *
     * @param arm the arm
     * @param episode the experience's index, &ge; 0
     * @param seed the experience's seed
     * @param trainingSize the number of training postures, &ge; 1
     * @param goalCount the number of goals, &ge; 1
     * @param sampling how goals are spread over the reachable zone
     * @return the experience
     * @throws IllegalArgumentException if a count is out of range
     */
    public static ComparisonExperience create(PlanarArm arm, int episode, long seed, int trainingSize,
            int goalCount, GoalSampling sampling) {
        Objects.requireNonNull(arm, "arm");
        Objects.requireNonNull(sampling, "sampling");
        if (goalCount < 1) {
            throw new IllegalArgumentException("goalCount must be >= 1, got " + goalCount);
        }
        TrainingSet training = TrainingSet.forExperience(arm, trainingSize, seed);
        return new ComparisonExperience(episode, seed, training, goals(arm, seed, goalCount, sampling));
    }

    /**
     * @param arm the arm
     * @param seed the experience's seed
     * @param count the number of goals
     * @param sampling how goals are spread over the reachable zone
     * @return the goals {@link LearningExperience} gives its learner with that seed
     */
    static List<Point2> goals(PlanarArm arm, long seed, int count, GoalSampling sampling) {
        SeededRandom rng = new SeededRandom(SeededRandom.derive(seed, LearningExperience.GOAL_STREAM));
        ReachableZone zone = arm.reachableZone();
        List<Point2> goals = new ArrayList<>(count);
        for (int i = 0; i < count; i++) {
            goals.add(zone.sample(sampling, rng));
        }
        return goals;
    }

    /** @return the arm of the experience */
    public PlanarArm arm() {
        return training.arm();
    }

    /**
     * Trains a fresh model of {@code method} on the training set, asks it every goal and measures
     * the goal errors E_T ({@link GoalError#normalized}) and the times.
     *
     * @param method the method
     * @return the method's row for this experience
     * @throws IllegalStateException if the model answers a goal with the wrong number of angles
     */
    public ComparisonResult evaluate(ComparisonMethod method) {
        Objects.requireNonNull(method, "method");
        PlanarArm arm = arm();
        ReachableZone zone = arm.reachableZone();
        InverseModel model = method.create(arm, seed);
        long t0 = System.nanoTime();
        model.train(training);
        long t1 = System.nanoTime();
        double[][] answers = new double[goals.size()][];
        for (int i = 0; i < answers.length; i++) {
            answers[i] = model.solve(goals.get(i));
        }
        long t2 = System.nanoTime();
        double[] errors = new double[answers.length];
        for (int i = 0; i < answers.length; i++) {
            if (answers[i] == null || answers[i].length != arm.joints()) {
                throw new IllegalStateException(method.name() + " must answer " + arm.joints()
                        + " angles, got " + (answers[i] == null ? "null" : answers[i].length));
            }
            errors[i] = GoalError.normalized(goals.get(i), arm.endEffector(answers[i]), zone);
        }
        return ComparisonResult.of(method.name(), arm.joints(), episode, seed, errors,
                (t1 - t0) * 1e-9, (t2 - t1) * 1e-6 / answers.length);
    }
}
