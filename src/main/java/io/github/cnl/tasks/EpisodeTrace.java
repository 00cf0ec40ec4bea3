package io.github.cnl.tasks;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * An {@link Episode} in detail, for pictures and checks: its outcome, the trained learner, the
 * learning samples in the order they were learnt, the goals and the answers in the order they
 * were asked, and the error of each answer. The learner is the live object the episode
 * trained; exploiting it again does not change it. Otherwise immutable: arrays are copied in and
 * out.
 */
public final class EpisodeTrace {

    private final EpisodeOutcome outcome;
    private final TaskLearner learner;
    private final List<double[]> samples;
    private final List<double[]> goals;
    private final List<Answer> answers;
    private final double[] errors;

    /**
     * A trace of one episode.
     *
     * @param outcome the measures of the episode
     * @param learner the trained learner (held, not copied)
     * @param samples the learning samples, in learning order (deep-copied)
     * @param goals the goals, in exploitation order (deep-copied)
     * @param answers the answer to each goal, in the same order
     * @param errors the error of each answer, in the same order (copied)
     * @throws IllegalArgumentException if there are not as many answers and errors as goals
     */
    public EpisodeTrace(EpisodeOutcome outcome, TaskLearner learner, List<double[]> samples,
            List<double[]> goals, List<Answer> answers, double[] errors) {
        this.outcome = Objects.requireNonNull(outcome, "outcome");
        this.learner = Objects.requireNonNull(learner, "learner");
        this.samples = deepCopy(samples);
        this.goals = deepCopy(goals);
        this.answers = List.copyOf(answers);
        this.errors = errors.clone();
        if (this.answers.size() != this.goals.size() || this.errors.length != this.goals.size()) {
            throw new IllegalArgumentException("answers and errors must hold one entry per goal (" + this.goals.size()
                    + "), got " + this.answers.size() + " and " + this.errors.length);
        }
    }

    /** {@return the measures of the episode} */
    public EpisodeOutcome outcome() {
        return outcome;
    }

    /** {@return the trained learner (the live object)} */
    public TaskLearner learner() {
        return learner;
    }

    /** {@return copies of the learning samples, in learning order} */
    public List<double[]> samples() {
        return deepCopy(samples);
    }

    /** {@return copies of the goals, in exploitation order} */
    public List<double[]> goals() {
        return deepCopy(goals);
    }

    /** {@return the answers, one per goal, in exploitation order} */
    public List<Answer> answers() {
        return answers;
    }

    /** {@return a copy of the error of each answer, in exploitation order} */
    public double[] errors() {
        return errors.clone();
    }

    private static List<double[]> deepCopy(List<double[]> vectors) {
        List<double[]> copy = new ArrayList<>(vectors.size());
        for (double[] v : vectors) {
            copy.add(v.clone());
        }
        return List.copyOf(copy);
    }

    @Override
    public String toString() {
        return "EpisodeTrace[outcome=" + outcome + ", samples=" + samples.size() + ", goals=" + goals.size() + "]";
    }
}
