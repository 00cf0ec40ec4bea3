package io.github.cnl.studies;

import io.github.cnl.experiment.Cell;
import java.util.List;

/**
 * How a comparison's query is answered from what was learnt: one method of {@code compare}, a value
 * of the comparison's method axis ({@link AnswerMethods#axis()}). A method learns the postures of an
 * episode and answers its goals, both given as {@code double[]} of the task's dimensions
 * ({@link AnswerData}) over any arm, so that a new kinematic chain needs no change here. A new method
 * is one implementation and one {@link AnswerMethods.Builder#register} line.
 */
public interface AnswerMethod {

    /** {@return the method's name: its value of {@code --methods} and in {@code compare.csv}} */
    String name();

    /** {@return the other names {@code --methods} reads this method by, none by default} */
    default List<String> aliases() {
        return List.of();
    }

    /**
     * {@return whether the method executes postures on the arm: it then has a row per attempt count
     *     k &ge; 1 ({@link ArmAxes#ATTEMPTS}), else one row at 0 attempts; false by default}
     */
    default boolean executes() {
        return false;
    }

    /**
     * {@return the neighbourhood multiplier k_N of the learner that answers, as {@code compare.csv}
     *     writes it; empty (the default) for a method without a learner}
     *
     * @param cell a comparison's cell of this method
     */
    default String neighborhood(Cell cell) {
        return "";
    }

    /**
     * Learns the episode's postures and answers every goal. The methods of one episode share its
     * seed (the method does not enter it), so they see the same postures and goals; a method with
     * randomness of its own derives its stream from {@link AnswerData#seed()}.
     *
     * @param cell the comparison's cell: the learners read ρ, ε, w_endo and the best k_N from it
     * @param data the episode's postures and goals
     * @return every goal's error, a share of the reach's diameter, with the two times
     * @throws IllegalArgumentException if the method cannot run on the cell's task
     */
    AnsweredGoals evaluate(Cell cell, AnswerData data);
}
