package io.github.cnl.cli;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.TaskLearner;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.table.TableTask;
import java.util.function.BooleanSupplier;

/**
 * Learns the rows of a table task, pass after pass, into a new learner or one that already learnt
 * (a saved model, continued). A new learner is exactly {@link Episode#learn()}'s: its seed is
 * {@code SeededRandom.derive(seed, Episode.LEARNER_STREAM)} and the rows are drawn in the
 * task's order from {@code derive(seed, Episode.EXPLORATION_STREAM)}; a continued learner keeps
 * its own generator and the rows are drawn from the same stream.
 */
final class TableTraining {

    private TableTraining() {
    }

    /**
     * @param config the learner's configuration (its seed is replaced)
     * @param seed the learn seed
     * @return a new learner as {@link Episode} would make it
     */
    static TaskLearner newLearner(LearnerConfig config, int outputs, long seed) {
        return new TaskLearner(config.toBuilder().seed(SeededRandom.derive(seed, Episode.LEARNER_STREAM)).build(),
                outputs);
    }

    /**
     * Learns every row of the task's training table {@code passes} times.
     *
     * @param learner the learner, new or continued
     * @param task the task, holding its training table
     * @param passes the passes, at least 1
     * @param seed the learn seed, from which the row order derives
     * @param progress counts the cycles
     * @return the learner, having learnt
     */
    static TaskLearner learn(TaskLearner learner, TableTask task, int passes, long seed, LearningProgress progress) {
        return learn(learner, task, rows(task, seed), passes, progress);
    }

    /**
     * @param task the task, holding its training table
     * @param seed the learn seed
     * @return its rows, pass after pass, in the order {@link #learn} draws them
     */
    static VectorSource rows(TableTask task, long seed) {
        return task.exploration(new SeededRandom(SeededRandom.derive(seed, Episode.EXPLORATION_STREAM)));
    }

    /**
     * Learns {@code passes} more passes of a task's rows, drawn from a source that goes on where
     * the previous passes stopped.
     *
     * @param learner the learner
     * @param task the task, holding its training table
     * @param rows its rows, from {@link #rows}
     * @param passes the passes to learn
     * @param progress counts the cycles
     * @return the learner, having learnt
     */
    static TaskLearner learn(TaskLearner learner, TableTask task, VectorSource rows, int passes,
            LearningProgress progress) {
        long cycles = (long) task.training().orElseThrow().rowCount() * passes;
        progress.start(cycles);
        for (long c = 0; c < cycles; c++) {
            double[] sample = rows.next();
            learner.learn(task.perceptions(sample), task.outputs(sample));
            progress.cycle();
        }
        progress.finish();
        return learner;
    }

    /**
     * Learns {@code passes} more passes of a task's rows, as {@link #learn}, unless {@code stop}
     * says to stop, which it is asked before every {@value #STOP_EVERY}th row.
     *
     * @param learner the learner
     * @param task the task, holding its training table
     * @param rows its rows, from {@link #rows}
     * @param passes the passes to learn
     * @param stop whether to stop
     * @return whether every row of the passes was learnt
     */
    static boolean learnUnless(TaskLearner learner, TableTask task, VectorSource rows, int passes,
            BooleanSupplier stop) {
        long cycles = (long) task.training().orElseThrow().rowCount() * passes;
        for (long c = 0; c < cycles; c++) {
            if (c % STOP_EVERY == 0 && stop.getAsBoolean()) {
                return false;
            }
            double[] sample = rows.next();
            learner.learn(task.perceptions(sample), task.outputs(sample));
        }
        return true;
    }

    /** How many rows {@link #learnUnless} learns between two questions to stop. */
    static final int STOP_EVERY = 64;
}
