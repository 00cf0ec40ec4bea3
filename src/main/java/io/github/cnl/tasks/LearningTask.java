package io.github.cnl.tasks;

import java.util.List;
import java.util.random.RandomGenerator;

/**
 * What a learning task is, for the learner and for an {@link Episode}: how a sample of the
 * world becomes the learner's perceptions and its m &ge; 1 outputs, how learning samples are drawn
 * (the exploration), which goals are asked for and how (the exploitation's {@link Query}), how an
 * {@link Answer} is scored, and a {@link TaskDescription} from which a {@link TaskFactory} rebuilds
 * the task.
 *
 * <p>Samples and goals are plain vectors whose meaning the task gives: for an arm, a sample is a
 * posture in radians and a goal a point of the task space; for a table, both are a row (its inputs
 * then its outputs). Every method leaves its arguments unchanged and returns new arrays.
 * Implementations are immutable; the sources they hand out are not.
 */
public interface LearningTask {

    /** {@return the number n &ge; 1 of the learner's perceptions} */
    int perceptions();

    /** {@return the number m &ge; 1 of outputs the learner predicts} */
    int outputs();

    /** {@return the names of the perceptions, in order (n names, for tables and pictures)} */
    List<String> perceptionNames();

    /** {@return the names of the outputs, in order (m names)} */
    List<String> outputNames();

    /** {@return the length of a sample vector} */
    int sampleLength();

    /**
     * {@return the learner's n perceptions for it}
     *
     * @param sample a sample of {@link #sampleLength()} finite values
     * @throws IllegalArgumentException if the sample is malformed
     */
    double[] perceptions(double[] sample);

    /**
     * {@return the m outputs the learner is taught for it (the oracle)}
     *
     * @param sample a sample of {@link #sampleLength()} finite values
     * @throws IllegalArgumentException if the sample is malformed
     */
    double[] outputs(double[] sample);

    /**
     * The exploration: how learning samples are drawn.
     *
     * @param rng the generator the source draws from (owned by the source from now on)
     * @return a source of samples
     * @throws IllegalStateException if the task has nothing to draw from (a table without rows)
     */
    VectorSource exploration(RandomGenerator rng);

    /** {@return the length of a goal vector} */
    int goalLength();

    /**
     * The goal sampling of the exploitation.
     *
     * @param rng the generator the source draws from (owned by the source from now on)
     * @return a source of goals, each {@link #reachable} by construction
     * @throws IllegalStateException if the task has nothing to draw from (a table without rows)
     */
    VectorSource goals(RandomGenerator rng);

    /**
     * The reachable zone: the goals this task can be asked for.
     *
     * @param goal a goal vector
     * @return whether it has {@link #goalLength()} finite values and lies in the zone
     */
    boolean reachable(double[] goal);

    /**
     * {@return what the learner is given to answer it}
     *
     * @param goal a goal of {@link #goalLength()} finite values
     * @throws IllegalArgumentException if the goal is malformed
     */
    Query query(double[] goal);

    /**
     * {@return how a learner answers a query of this task: {@link TaskLearner#answer}, its own
     *     answer, by default}
     *
     * @param learner a learner trained on the task
     * @param query a query of this task ({@link #query})
     * @throws IllegalArgumentException if the query does not fit the learner
     * @throws IllegalStateException if nothing was learnt yet
     */
    default Answer answer(TaskLearner learner, Query query) {
        return learner.answer(query);
    }

    /**
     * Scores an answer: how far it falls from the goal, in the task's own normalisation (for an
     * arm, the distance from the goal to where the answered posture puts the end effector, divided
     * by the diameter of the reachable zone).
     *
     * @param goal the goal asked for
     * @param answer the learner's answer to {@link #query(double[]) query(goal)}
     * @return the error, finite and &ge; 0
     * @throws IllegalArgumentException if the goal or the answer is malformed
     */
    double error(double[] goal, Answer answer);

    /** {@return the description from which this task's factory rebuilds it} */
    TaskDescription description();
}
