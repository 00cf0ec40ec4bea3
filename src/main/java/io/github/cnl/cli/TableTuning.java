package io.github.cnl.cli;

import io.github.cnl.core.AnswerMode;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.tasks.TaskLearner;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.table.DataTable;
import io.github.cnl.tasks.table.OutputErrors;
import io.github.cnl.tasks.table.ScoreReport;
import io.github.cnl.tasks.table.TableModel;
import io.github.cnl.tasks.table.TableSettings;
import io.github.cnl.tasks.table.TableTask;
import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.BooleanSupplier;
import java.util.function.LongSupplier;

/**
 * {@code cnl learn --tune}: a seeded held-out selection of the table settings. One fifth of the rows
 * ({@link #VALIDATION_FRACTION}, drawn from {@code derive(seed, HeldOutRows.TUNE_STREAM)}) is held
 * out; for each training setting of the grid (ρ, margin fraction, k_N) a learner learns the other
 * rows pass after pass, and after each pass in {@link #PASSES} both answers are scored on the rows
 * held out (their worst output's RMSE over the truth's standard deviation,
 * {@link OutputErrors#worstRelativeError()}); so one training scores every pass and answer. The
 * best setting is the lowest error, the first in the grid's order on a tie. The trainings run on
 * {@code threads} threads; each one's numbers do not depend on the others nor on the thread count.
 * The budget bounds the whole command: the grid gets the share {@code budget / (1 + f)}, f the
 * ratio of all rows to the rows kept, so that the final training on every row, at most f times a
 * training of the grid, fits in the rest. A training starts only while the time spent plus the
 * longest training so far fits the grid's share, and one still running when that share is spent
 * stops at the next row, keeping the scores of the passes it finished; the first training always
 * finishes its first pass.
 */
final class TableTuning {

    /** The fraction of the rows held out to compare the settings. */
    static final double VALIDATION_FRACTION = 0.2;
    /** The precision ranges tried, in the grid's order. */
    static final List<Double> PRECISIONS = List.of(0.05, 0.1, 0.2, 0.02);
    /** The neighbourhood multipliers tried, in the grid's order. */
    static final List<Double> NEIGHBORHOODS = List.of(0.0, 4.0);
    /** The error margin fractions tried, in the grid's order. */
    static final List<Double> MARGINS = List.of(0.02, 0.005, 0.05);
    /** The passes scored, after each of which both answers are scored. */
    static final List<Integer> PASSES = List.of(1, 2, 3);

    /**
     * One setting scored.
     *
     * @param settings the setting
     * @param error the worst output's RMSE over the truth's standard deviation on the rows held out
     */
    record Trial(TableSettings settings, double error) {
    }

    /**
     * The settings tried and the best.
     *
     * @param trials every setting scored, in the grid's order
     * @param best the best setting
     * @param trainings the trainings run, of {@code planned}
     * @param planned the trainings of the grid
     */
    record Result(List<Trial> trials, TableSettings best, int trainings, int planned) {
    }

    private TableTuning() {
    }

    /**
     * @return the training settings of the grid, in its order: ρ varies fastest, then k_N, then the
     *     margin fraction (the order in which they matter on the benchmark tables), so that a budget
     *     that stops the grid early has tried every ρ first (passes and answer are scored inside
     *     each training)
     */
    static List<TableSettings> grid() {
        List<TableSettings> grid = new ArrayList<>();
        for (double margin : MARGINS) {
            for (double kN : NEIGHBORHOODS) {
                for (double rho : PRECISIONS) {
                    grid.add(new TableSettings(rho, kN, margin, PASSES.get(PASSES.size() - 1), AnswerMode.PAPER));
                }
            }
        }
        return grid;
    }

    /**
     * Tunes.
     *
     * @param task the rows to tune on (the model's training rows, at least 2)
     * @param seed the learn seed
     * @param endogenousWeight the endogenous weight of every learner
     * @param threads the trainings run at once, at least 1
     * @param budgetNanos the time budget, 0 for none
     * @param clock a nanosecond clock
     * @param out where each setting tried is printed, one line each
     * @return the settings tried and the best
     */
    static Result tune(TableTask task, long seed, double endogenousWeight, int threads, long budgetNanos,
            LongSupplier clock, PrintWriter out) {
        DataTable rows = task.training().orElseThrow();
        int held = Math.max(1, HeldOutRows.count(rows.rowCount(), VALIDATION_FRACTION));
        HeldOutRows.Split split = HeldOutRows.split(rows, held, seed, HeldOutRows.TUNE_STREAM);
        TableTask fit = TableTask.of(task.columns(), split.kept()).withOrder(task.order());
        double finalScale = (double) rows.rowCount() / split.kept().rowCount();
        List<TableSettings> grid = grid();
        long start = clock.getAsLong();
        Budget budget = new Budget(start, budgetNanos, finalScale, clock);
        ExecutorService pool = Executors.newFixedThreadPool(threads);
        List<Future<List<Trial>>> futures = new ArrayList<>();
        try {
            for (int g = 0; g < grid.size(); g++) {
                TableSettings s = grid.get(g);
                boolean first = g == 0;
                futures.add(pool.submit(() -> budget.admit(first) ? budget.timed(() -> train(fit, split.heldOut(), s,
                        seed, endogenousWeight, first, budget::spent)) : List.of()));
            }
            List<Trial> trials = new ArrayList<>();
            int trainings = 0;
            for (Future<List<Trial>> f : futures) {
                List<Trial> t = f.get();
                trainings += t.isEmpty() ? 0 : 1;
                for (Trial trial : t) {
                    out.println(line(trial));
                }
                trials.addAll(t);
            }
            out.flush();
            Trial best = trials.get(0);
            for (Trial t : trials) {
                if (t.error() < best.error()) {
                    best = t;
                }
            }
            return new Result(trials, best.settings(), trainings, grid.size());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("tuning interrupted", e);
        } catch (ExecutionException e) {
            throw e.getCause() instanceof RuntimeException r ? r : new IllegalStateException(e.getCause());
        } finally {
            pool.shutdownNow();
        }
    }

    /**
     * One training of a grid setting, scored after each pass of {@link #PASSES} with both answers;
     * it stops at the row where {@code spent} says the grid's share of the budget is spent (the
     * first training not before its first pass), keeping the passes it finished.
     */
    private static List<Trial> train(TableTask fit, DataTable heldOut, TableSettings s, long seed,
            double endogenousWeight, boolean first, BooleanSupplier spent) {
        LearnerConfig config = s.config(fit, seed).toBuilder().endogenousWeight(endogenousWeight).build();
        TaskLearner learner = TableTraining.newLearner(config, fit.outputs(), seed);
        TableModel model = new TableModel(learner.learner(), fit, Optional.empty());
        List<Trial> trials = new ArrayList<>();
        VectorSource rows = TableTraining.rows(fit, seed);
        int done = 0;
        for (int passes : PASSES) {
            BooleanSupplier stop = first && done == 0 ? () -> false : spent;
            if (!TableTraining.learnUnless(learner, fit, rows, passes - done, stop)) {
                break;
            }
            done = passes;
            for (AnswerMode answer : AnswerMode.values()) {
                ScoreReport r = model.score(heldOut, answer);
                trials.add(new Trial(s.withPasses(passes).withAnswer(answer), r.model().worstRelativeError()));
            }
        }
        return trials;
    }

    /**
     * @param t a trial
     * @return its line: the setting and its error on the rows held out
     */
    static String line(Trial t) {
        TableSettings s = t.settings();
        return String.format(Locale.ROOT, "tune: precision %s, margin-fraction %s, neighborhood %s, passes %d,"
                + " answer %s: held-out error %.6g", s.precisionRange(), s.marginFraction(), s.neighborhoodMultiplier(),
                s.passes(), s.answer().name().toLowerCase(Locale.ROOT), t.error());
    }

    /** Which trainings may start, from the time spent and the longest training so far. */
    private static final class Budget {

        private final long start;
        private final long budget;
        private final LongSupplier clock;
        private long longest;

        Budget(long start, long budget, double finalScale, LongSupplier clock) {
            this.start = start;
            this.budget = budget == 0 ? 0 : Math.max(1, (long) (budget / (1 + finalScale)));
            this.clock = clock;
        }

        synchronized boolean admit(boolean first) {
            if (first || budget == 0) {
                return true;
            }
            return clock.getAsLong() - start + longest <= budget;
        }

        /** @return whether the grid's share of the budget is spent (never without a budget) */
        boolean spent() {
            return budget != 0 && clock.getAsLong() - start > budget;
        }

        <T> T timed(java.util.function.Supplier<T> work) {
            long t0 = clock.getAsLong();
            T result = work.get();
            long t = clock.getAsLong() - t0;
            synchronized (this) {
                longest = Math.max(longest, t);
            }
            return result;
        }
    }
}
