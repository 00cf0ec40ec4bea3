package io.github.cnl.bench.tables;

import io.github.cnl.core.AnswerMode;
import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.Protocol;
import io.github.cnl.tasks.table.TableSettings;
import io.github.cnl.tasks.table.TableTask;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * The table benchmark (a hand-run main, not a test): for each benchmark table ({@link BenchTables}),
 * the held-out score ({@link Score}) of cnl learnt as {@code cnl learn} learns a file (the table task,
 * {@link TableSettings#config}, its passes in seeded shuffled order), answered by the pooled and by
 * the paper's rule, beside nearest neighbour, the mean of 10, local linear regression and kernel
 * ridge regression ({@link ReferenceLearners}).
 *
 * <p>{@code mvn -o -q test-compile exec:java -Dexec.mainClass=io.github.cnl.bench.tables.TableBenchmark
 * -Dexec.classpathScope=test}; {@code -Dtables.names=smooth,robot7}, {@code -Dtables.seeds=1,2,3} (the
 * score is the mean over the seeds), {@code -Dtables.krr=false} to skip kernel ridge,
 * {@code -Dtables.grid=true} for a sweep of the settings instead: {@code -Dtables.rho=0.02,0.05},
 * {@code -Dtables.kn=0,2}, {@code -Dtables.margin=0.01,0.02}, {@code -Dtables.passes=1,3}.
 */
public final class TableBenchmark {

    private TableBenchmark() {
    }

    /**
     * Learns a table as {@code cnl learn} does.
     *
     * @param table the table
     * @param settings the settings
     * @param seed the learner's and the row order's seed
     * @return the learner
     */
    public static ContextLearner learn(BenchTable table, TableSettings settings, long seed) {
        TableTask task = table.task();
        LearnerConfig config = settings.config(task, seed);
        int cycles = table.train().length * settings.passes();
        return new Episode(config, task, Protocol.builder().learningCycles(cycles).build(), seed).learn()
                .learner();
    }

    /**
     * @param learner a learner of the table
     * @param table the table
     * @param answer how to answer
     * @return the held-out score
     */
    public static double score(ContextLearner learner, BenchTable table, AnswerMode answer) {
        return Score.worst(table, learner.predictAll(table.testInputs(), answer));
    }

    /** @param args none; see the class comment for the properties */
    public static void main(String[] args) {
        List<String> names = List.of(System.getProperty("tables.names", String.join(",", BenchTables.names()))
                .split(","));
        long[] seeds = Arrays.stream(System.getProperty("tables.seeds", "1").split(",")).mapToLong(Long::parseLong)
                .toArray();
        if (Boolean.getBoolean("tables.grid")) {
            grid(names, seeds);
            return;
        }
        boolean krr = Boolean.parseBoolean(System.getProperty("tables.krr", "true"));
        System.out.println("| table | cnl defaults (pooled) | paper answer | 1-NN | 10-NN | local linear | kernel ridge"
                + " | contexts | LLR k, KRR setting |");
        System.out.println("|---|---|---|---|---|---|---|---|---|");
        for (String name : names) {
            double[] s = new double[7];
            String chosen = "";
            for (long seed : seeds) {
                BenchTable table = BenchTables.of(name, seed);
                ContextLearner learner = learn(table, TableSettings.defaults(), seed);
                s[0] += score(learner, table, AnswerMode.POOLED) / seeds.length;
                s[1] += score(learner, table, AnswerMode.PAPER) / seeds.length;
                s[2] += Score.worst(table, ReferenceLearners.nearest(table, 1)) / seeds.length;
                s[3] += Score.worst(table, ReferenceLearners.nearest(table, 10)) / seeds.length;
                ReferenceLearners.Fit llr = ReferenceLearners.localLinear(table, seed);
                s[4] += Score.worst(table, llr.predictions()) / seeds.length;
                chosen = llr.chosen();
                if (krr) {
                    ReferenceLearners.Fit k = ReferenceLearners.kernelRidge(table, seed);
                    s[5] += Score.worst(table, k.predictions()) / seeds.length;
                    chosen += "; " + k.chosen();
                }
                s[6] += (double) learner.statistics().contextsAlive() / seeds.length;
            }
            System.out.printf(Locale.ROOT, "| %s | %.3g | %.3g | %.3g | %.3g | %.3g | %s | %.0f | %s |%n", name, s[0],
                    s[1], s[2], s[3], s[4], krr ? String.format(Locale.ROOT, "%.3g", s[5]) : "-", s[6],
                    seeds.length == 1 ? chosen : "(last seed) " + chosen);
        }
    }

    private static double[] doubles(String key, String fallback) {
        return Arrays.stream(System.getProperty(key, fallback).split(",")).mapToDouble(Double::parseDouble).toArray();
    }

    private static void grid(List<String> names, long[] seeds) {
        double[] rhos = doubles("tables.rho", "0.02,0.05,0.1");
        double[] kns = doubles("tables.kn", "0,2");
        double[] margins = doubles("tables.margin", "0.01,0.02,0.05");
        double[] passes = doubles("tables.passes", "1,3");
        System.out.println("table,rho,kn,margin,passes,pooled,paper,contexts,seconds");
        for (String name : names) {
            for (double rho : rhos) {
                for (double kn : kns) {
                    for (double margin : margins) {
                        for (double p : passes) {
                            TableSettings s = new TableSettings(rho, kn, margin, (int) p, AnswerMode.POOLED);
                            double pooled = 0;
                            double paper = 0;
                            double contexts = 0;
                            long start = System.nanoTime();
                            for (long seed : seeds) {
                                BenchTable table = BenchTables.of(name, seed);
                                ContextLearner learner = learn(table, s, seed);
                                pooled += score(learner, table, AnswerMode.POOLED) / seeds.length;
                                paper += score(learner, table, AnswerMode.PAPER) / seeds.length;
                                contexts += (double) learner.statistics().contextsAlive() / seeds.length;
                            }
                            System.out.printf(Locale.ROOT, "%s,%s,%s,%s,%d,%.4f,%.4f,%.0f,%.1f%n", name, rho, kn,
                                    margin, (int) p, pooled, paper, contexts, (System.nanoTime() - start) / 1e9);
                        }
                    }
                }
            }
        }
    }
}
