package io.github.cnl.studies;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.Answer;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.EpisodeOutcome;
import io.github.cnl.tasks.EpisodeTrace;
import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.Angles;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * One learning episode of the planar arm study (paper §5, docs/SPECIFICATION.md §11), in the terms of
 * {@link EpisodeParameters}: a learner is trained on random postures of an arm of equal
 * segments, then asked for postures reaching goals drawn in the reachable zone; each answer is
 * applied once, without correction, and scored by the goal error E<sub>T</sub>. It is the
 * task-generic {@link Episode} of {@link EpisodeParameters#task()}, whose streams it keeps:
 * the exploration from {@code SeededRandom.derive(s, 1)}, the goals from {@code derive(s, 2)} and
 * the learner's seed {@code derive(s, 3)}, so the same parameters give the same result, wall times
 * aside. Angles are given to the learner in {@link AngleUnit#CENTIRADIAN}, the unit of the paper's
 * error margin.
 */
public final class LearningEpisode {

    /** Index of the exploration stream derived from the episode's seed. */
    public static final long EXPLORATION_STREAM = Episode.EXPLORATION_STREAM;
    /** Index of the goal stream derived from the episode's seed. */
    public static final long GOAL_STREAM = Episode.GOAL_STREAM;
    /** Index of the learner's seed derived from the episode's seed. */
    public static final long LEARNER_STREAM = Episode.LEARNER_STREAM;

    private LearningEpisode() {
    }

    /**
     * Runs one learning episode.
     *
     * @param parameters the arm, the learner's parameters, the protocol and the seed
     * @return the outcome of its task-generic episode ({@link #episode}): the goal errors, the learner's
     *     counters at the end of the training and the wall times
     */
    public static EpisodeOutcome run(EpisodeParameters parameters) {
        return episode(parameters).run();
    }

    /**
     * Runs one learning episode and keeps what pictures need: the learner, the training end
     * points, the goals and the postures answered. Its outcome equals that of
     * {@link #run(EpisodeParameters)} with the same parameters, wall times aside.
     *
     * @param parameters the arm, the learner's parameters, the protocol and the seed
     * @return the detailed run
     */
    public static EpisodeRun runDetailed(EpisodeParameters parameters) {
        return runDetailed(episode(parameters), parameters);
    }

    /**
     * Runs an episode of the planar study in detail, as {@link #runDetailed(EpisodeParameters)}.
     *
     * @param episode the episode, {@link #episode} of the parameters or that with learner options
     * @param parameters its parameters
     * @return the detailed run
     */
    static EpisodeRun runDetailed(Episode episode, EpisodeParameters parameters) {
        EpisodeTrace trace = episode.trace();
        ArmTask task = (ArmTask) episode.task();
        PlanarArm arm = PlanarArm.equalSegments(parameters.joints(), parameters.armLength());
        List<Point2> endPoints = new ArrayList<>(parameters.trainingCycles());
        for (double[] posture : trace.samples()) {
            endPoints.add(arm.endEffector(posture));
        }
        List<Point2> goals = new ArrayList<>(parameters.exploitationCycles());
        for (double[] goal : trace.goals()) {
            goals.add(new Point2(goal[0], goal[1]));
        }
        List<double[]> postures = new ArrayList<>(parameters.exploitationCycles());
        for (Answer answer : trace.answers()) {
            postures.add(task.posture(answer));
        }
        return new EpisodeRun(trace.outcome(), trace.learner().learner(), arm,
                endPoints, goals, postures);
    }

    /**
     * {@return the task-generic episode they stand for: {@link #learnerConfig}, the planar task,
     *     the open-loop protocol and the seed}
     *
     * @param parameters the parameters of an episode of the planar study
     */
    public static Episode episode(EpisodeParameters parameters) {
        Objects.requireNonNull(parameters, "parameters");
        return new Episode(learnerConfig(parameters), parameters.task(), parameters.protocol(), parameters.seed());
    }

    /**
     * The learner's configuration for an episode: {@code joints + 1} perceptions, the
     * parameters' error margin, precision range, neighbourhood multiplier and endogenous weight, a
     * learning weight of {@link LearnerConfig#DEFAULT_LEARNING_WEIGHT} and the seed
     * {@code SeededRandom.derive(seed, LEARNER_STREAM)}; other settings at the learner's defaults.
     *
     * @param parameters the parameters of the episode
     * @return the configuration of its learner
     */
    public static LearnerConfig learnerConfig(EpisodeParameters parameters) {
        Objects.requireNonNull(parameters, "parameters");
        return LearnerConfig.builder()
                .perceptions(parameters.joints() + 1)
                .errorMargin(parameters.errorMargin())
                .precisionRange(parameters.precisionRange())
                .neighborhoodMultiplier(parameters.neighborhoodMultiplier())
                .endogenousWeight(parameters.endogenousWeight())
                .learningWeight(LearnerConfig.DEFAULT_LEARNING_WEIGHT)
                .seed(SeededRandom.derive(parameters.seed(), LEARNER_STREAM))
                .build();
    }
}
