package io.github.cnl.studies;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.Measures;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.SampleSummary;
import io.github.cnl.tasks.arm.GoalError;
import io.github.cnl.tasks.arm.GoalSampling;
import io.github.cnl.tasks.arm.InverseModel;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import io.github.cnl.tasks.arm.ReachableZone;
import io.github.cnl.tasks.arm.TrainingSet;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * The data of one episode of a comparison, the same for every method: the training postures and
 * the goals. Both come from the episode seed by the streams of {@link LearningEpisode}: the
 * postures from {@code derive(seed, 1)} ({@link TrainingSet#forEpisode}), the goals from
 * {@code derive(seed, 2)}, drawn by {@link ReachableZone#sample} one after the other; so a learner
 * trained on them scores exactly as {@code LearningEpisode} with that seed.
 *
 * @param seed the episode's seed
 * @param training the training postures and their end points
 * @param goals the goals, at least one (an unmodifiable copy)
 */
record ComparisonEpisode(long seed, TrainingSet training, List<Point2> goals) {

    /** The metric of the mean goal error, a fraction of the reachable diameter. */
    public static final String MEAN_ERROR = "mean_error";
    /** The metric of the median goal error. */
    public static final String MEDIAN_ERROR = "median_error";
    /** The metric of the goal errors' sample standard deviation within the episode. */
    public static final String STD_ERROR = "std_error";
    /** The metric of the training time, in seconds. */
    public static final String TRAIN_S = "train_s";
    /** The metric of the mean time of one answer, in milliseconds. */
    public static final String QUERY_MS = "query_ms";

    /**
     * Checks and copies.
     *
     * @param seed the episode's seed
     * @param training the training postures and their end points
     * @param goals the goals, at least one (copied)
     * @throws IllegalArgumentException if there is no goal
     */
    public ComparisonEpisode {
        Objects.requireNonNull(training, "training");
        goals = List.copyOf(goals);
        if (goals.isEmpty()) {
            throw new IllegalArgumentException("goals must hold >= 1 goal, got 0");
        }
    }

    /**
     * The episode of the given seed.
     *
     * @param arm the arm
     * @param seed the episode's seed
     * @param trainingSize the number of training postures, &ge; 1
     * @param goalCount the number of goals, &ge; 1
     * @param sampling how goals are spread over the reachable zone
     * @return the episode
     * @throws IllegalArgumentException if a count is out of range
     */
    public static ComparisonEpisode create(PlanarArm arm, long seed, int trainingSize, int goalCount,
            GoalSampling sampling) {
        Objects.requireNonNull(arm, "arm");
        Objects.requireNonNull(sampling, "sampling");
        if (goalCount < 1) {
            throw new IllegalArgumentException("goalCount must be >= 1, got " + goalCount);
        }
        TrainingSet training = TrainingSet.forEpisode(arm, trainingSize, seed);
        SeededRandom rng = new SeededRandom(SeededRandom.derive(seed, Episode.GOAL_STREAM));
        ReachableZone zone = arm.reachableZone();
        List<Point2> goals = new ArrayList<>(goalCount);
        for (int i = 0; i < goalCount; i++) {
            goals.add(zone.sample(sampling, rng));
        }
        return new ComparisonEpisode(seed, training, goals);
    }

    /**
     * The episode of a comparison's cell: its arm ({@link ArmAxes#JOINTS}, {@link ArmAxes#ARM_LENGTH}),
     * {@link ArmAxes#TRAIN} postures and {@link ArmAxes#EXPLOIT} goals drawn by {@link ArmAxes#GOALS}.
     *
     * @param cell the cell
     * @param seed the episode's seed
     * @return the episode
     */
    public static ComparisonEpisode of(Cell cell, long seed) {
        PlanarArm arm = PlanarArm.equalSegments(cell.get(ArmAxes.JOINTS), cell.get(ArmAxes.ARM_LENGTH));
        return create(arm, seed, cell.get(ArmAxes.TRAIN), cell.get(ArmAxes.EXPLOIT), cell.get(ArmAxes.GOALS));
    }

    /** @return the arm of the episode */
    public PlanarArm arm() {
        return training.arm();
    }

    /**
     * Trains a fresh model on the training set, asks it every goal and measures the goal errors E_T
     * ({@link GoalError#normalized}) and the times.
     *
     * @param model an untrained model for this episode's arm
     * @return {@value #MEAN_ERROR}, {@value #MEDIAN_ERROR}, {@value #STD_ERROR}, {@value #TRAIN_S} and
     *     {@value #QUERY_MS}
     * @throws IllegalStateException if the model answers a goal with the wrong number of angles
     */
    public Measures evaluate(InverseModel model) {
        AnsweredGoals a = answer(model);
        return measures(a.errors(), Double.NaN, a.trainSeconds(), a.queryMillis());
    }

    /**
     * Trains a fresh model on the training set, asks it every goal and gives the goal errors E_T
     * ({@link GoalError#normalized}) and the times.
     *
     * @param model an untrained model for this episode's arm
     * @return every goal's error, the training's time and the mean time of an answer
     * @throws IllegalStateException if the model answers a goal with the wrong number of angles
     */
    AnsweredGoals answer(InverseModel model) {
        Objects.requireNonNull(model, "model");
        PlanarArm arm = arm();
        ReachableZone zone = arm.reachableZone();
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
                throw new IllegalStateException(model.name() + " must answer " + arm.joints()
                        + " angles, got " + (answers[i] == null ? "null" : answers[i].length));
            }
            errors[i] = GoalError.normalized(goals.get(i), arm.endEffector(answers[i]), zone);
        }
        return new AnsweredGoals(errors, (t1 - t0) * 1e-9, (t2 - t1) * 1e-6 / answers.length);
    }

    /**
     * {@return a comparison row's measures: the goal errors' mean, median, deviation and
     *     {@link GoalErrorMetrics}, and the two times}
     *
     * @param errors every goal's error, a share of 2L
     * @param metresPerShare the task's 2L in metres for a robot's chain, NaN for a task in length units
     * @param trainSeconds the training's wall time
     * @param queryMillis the mean wall time of a query
     */
    static Measures measures(double[] errors, double metresPerShare, double trainSeconds, double queryMillis) {
        SampleSummary summary = SampleSummary.of(errors);
        Measures.Builder b = Measures.builder().put(MEAN_ERROR, summary.mean()).put(MEDIAN_ERROR, summary.median())
                .put(STD_ERROR, summary.std());
        return GoalErrorMetrics.put(b, errors, metresPerShare).put(TRAIN_S, trainSeconds).put(QUERY_MS, queryMillis)
                .build();
    }
}
