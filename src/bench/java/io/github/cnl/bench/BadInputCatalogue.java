package io.github.cnl.bench;

import io.github.cnl.cli.CnlCommand;
import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.ContextSnapshot;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerListener;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.persist.LearnerFile;
import io.github.cnl.reach.FitSettings;
import io.github.cnl.reach.ReachSettings;
import io.github.cnl.reach.Reacher;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.arm.InverseKinematicsTask;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.SpatialArm;
import io.github.cnl.tasks.table.CsvTables;
import io.github.cnl.tasks.table.InvalidTableException;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringReader;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.function.Consumer;
import picocli.CommandLine;

/**
 * The enumerated kinds of bad call a user can make on the public API and the command line, each
 * with the exception it must raise and a word its message must hold (the argument's name).
 */
final class BadInputCatalogue {

    private BadInputCatalogue() {
    }

    /** A bad call on the fixture. */
    @FunctionalInterface
    interface Call {
        void run(Fixture f) throws Exception;
    }

    /**
     * One kind of bad call.
     *
     * @param group what it attacks
     * @param name what it does
     * @param names a word the message must hold
     * @param expected the exception it must throw
     * @param call the call
     * @param legitimate the part of the call that commits (null: none), replayed on a copy to get the
     *     state expected afterwards
     */
    record Case(String group, String name, String names, Class<? extends Throwable> expected, Call call,
            Consumer<ContextLearner> legitimate) {
    }

    /** A command line refused with exit code 2 and one line on stderr (the message). */
    static final class CliRefusal extends Exception {
        private static final long serialVersionUID = 1L;

        CliRefusal(String line) {
            super(line);
        }
    }

    /**
     * The learners attacked: {@code trained} (3 perceptions, 1 output, k_N 4, 200 situations),
     * {@code multi} (2 perceptions, 2 outputs, 200 situations), {@code empty} (nothing learnt), a good
     * saved file and scratch paths.
     */
    record Fixture(ContextLearner trained, ContextLearner multi, ContextLearner empty, SeededRandom stream,
            Path dir, Path goodFile, Path outDir) {

        static Fixture create(Path dir, long seed) throws IOException {
            SeededRandom stream = new SeededRandom(seed);
            ContextLearner trained = new ContextLearner(LearnerConfig.builder().perceptions(3).errorMargin(0.05)
                    .neighborhoodMultiplier(4).seed(seed + 1).build());
            ContextLearner multi = new ContextLearner(LearnerConfig.builder().perceptions(2).outputs(2)
                    .errorMargins(0.05, 0.1).seed(seed + 2).build());
            ContextLearner empty = new ContextLearner(LearnerConfig.builder().perceptions(3).seed(seed + 3).build());
            Fixture f = new Fixture(trained, multi, empty, stream, dir, dir.resolve("good.json"), dir.resolve("out"));
            for (int k = 0; k < 200; k++) {
                f.learnOne();
                double x = stream.nextDouble();
                double y = stream.nextDouble();
                multi.learn(new double[] {x, y}, new double[] {x + y, x * y});
            }
            LearnerFile.save(trained, f.goodFile);
            return f;
        }

        /** One situation of the smooth function on {@code trained}. */
        void learnOne() {
            double[] p = point(stream);
            trained.learn(p, smooth(p));
        }

        static double[] point(SeededRandom r) {
            return new double[] {r.nextDouble(), r.nextDouble(), r.nextDouble()};
        }

        static double smooth(double[] p) {
            return Math.sin(3 * p[0]) + p[1] * p[2];
        }
    }

    private static final double[] P = {0.5, 0.5, 0.5};

    /** @return every kind, in a fixed order */
    static List<Case> cases() {
        List<Case> c = new ArrayList<>();
        config(c);
        learn(c);
        exploit(c);
        snapshot(c);
        listeners(c);
        files(c);
        csv(c);
        arm(c);
        reach(c);
        cli(c);
        return c;
    }

    private static void add(List<Case> c, String group, String name, String names, Class<? extends Throwable> e,
            Call call) {
        c.add(new Case(group, name, names, e, call, null));
    }

    private static final Class<IllegalArgumentException> IAE = IllegalArgumentException.class;
    private static final Class<IllegalStateException> ISE = IllegalStateException.class;
    private static final Class<NullPointerException> NPE = NullPointerException.class;

    private static LearnerConfig.Builder b() {
        return LearnerConfig.builder().perceptions(3);
    }

    private static void config(List<Case> c) {
        String g = "config";
        add(c, g, "perceptions(0)", "perceptions", IAE, f -> b().perceptions(0));
        add(c, g, "perceptions(-1)", "perceptions", IAE, f -> b().perceptions(-1));
        add(c, g, "outputs(0)", "outputs", IAE, f -> b().outputs(0));
        add(c, g, "build() without perceptions", "perceptions", ISE, f -> LearnerConfig.builder().build());
        for (double v : new double[] {Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, -1, 0}) {
            add(c, g, "errorMargin(" + v + ")", "errorMargin", IAE, f -> b().errorMargin(v));
        }
        add(c, g, "errorMargins() none", "errorMargins", IAE, f -> b().errorMargins());
        add(c, g, "errorMargins(null)", "errorMargins", IAE, f -> b().errorMargins((double[]) null));
        add(c, g, "errorMargins(0.1, NaN)", "errorMargins[1]", IAE, f -> b().errorMargins(0.1, Double.NaN));
        add(c, g, "errorMargins of length 2 for 1 output", "errorMargins", ISE,
                f -> b().errorMargins(0.1, 0.2).build());
        add(c, g, "errorMargins of length 1 for 3 outputs", "errorMargins", ISE,
                f -> b().outputs(3).errorMargins(0.1).build());
        for (double v : new double[] {Double.NaN, Double.POSITIVE_INFINITY, -0.1, 0, 1.5}) {
            add(c, g, "precisionRange(" + v + ")", "precisionRange", IAE, f -> b().precisionRange(v));
        }
        for (double v : new double[] {Double.NaN, Double.POSITIVE_INFINITY, -1}) {
            add(c, g, "neighborhoodMultiplier(" + v + ")", "neighborhoodMultiplier", IAE,
                    f -> b().neighborhoodMultiplier(v));
        }
        for (double v : new double[] {Double.NaN, Double.NEGATIVE_INFINITY, -0.1, 0, 1e-8, 1, 2}) {
            add(c, g, "endogenousWeight(" + v + ")", "endogenousWeight", IAE, f -> b().endogenousWeight(v));
        }
        for (double v : new double[] {Double.NaN, Double.POSITIVE_INFINITY, 0, 1e-7, 1.5}) {
            add(c, g, "learningWeight(" + v + ")", "learningWeight", IAE, f -> b().learningWeight(v));
        }
        add(c, g, "youngSituations(-1)", "youngSituations", IAE, f -> b().youngSituations(-1));
        add(c, g, "predictionError(null)", "predictionError", IAE, f -> b().predictionError(null));
        add(c, g, "perceptionRanges lengths 2 and 1", "perceptionRanges", IAE,
                f -> b().perceptionRanges(new double[] {0, 0}, new double[] {1}));
        add(c, g, "perceptionRanges empty", "perceptionRanges", IAE,
                f -> b().perceptionRanges(new double[0], new double[0]));
        add(c, g, "perceptionRanges min = max", "perceptionRanges", IAE,
                f -> b().perceptionRanges(new double[] {0, 1, 0}, new double[] {1, 1, 1}));
        add(c, g, "perceptionRanges NaN", "perceptionRanges", IAE,
                f -> b().perceptionRanges(new double[] {0, Double.NaN, 0}, new double[] {1, 1, 1}));
        add(c, g, "perceptionRanges infinite", "perceptionRanges", IAE,
                f -> b().perceptionRanges(new double[] {0, 0, 0}, new double[] {1, Double.POSITIVE_INFINITY, 1}));
        add(c, g, "perceptionRanges 2 for 3 perceptions", "perceptionRanges", ISE,
                f -> b().perceptionRanges(new double[] {0, 0}, new double[] {1, 1}).build());
        add(c, g, "config.errorMargin(5)", "output", IAE, f -> f.trained().config().errorMargin(5));
        add(c, g, "new ContextLearner(null)", "config", IAE, f -> new ContextLearner(null));
        add(c, g, "fromState(null)", "state", IAE, f -> ContextLearner.fromState(null));
    }

    private static void learn(List<Case> c) {
        String g = "learn";
        add(c, g, "learn(P of 2)", "perceptions", IAE, f -> f.trained().learn(new double[] {0.1, 0.2}, 1));
        add(c, g, "learn(P of 4)", "perceptions", IAE, f -> f.trained().learn(new double[] {0.1, 0.2, 0.3, 0.4}, 1));
        add(c, g, "learn(P of 0)", "perceptions", IAE, f -> f.trained().learn(new double[0], 1));
        add(c, g, "learn(null, 1)", "perceptions", IAE, f -> f.trained().learn(null, 1));
        add(c, g, "learn(P with NaN)", "perception 1", IAE, f -> f.trained().learn(new double[] {0.1, Double.NaN, 0.3}, 1));
        add(c, g, "learn(P with +Inf)", "perception 2", IAE,
                f -> f.trained().learn(new double[] {0.1, 0.2, Double.POSITIVE_INFINITY}, 1));
        add(c, g, "learn(P with -Inf)", "perception 0", IAE,
                f -> f.trained().learn(new double[] {Double.NEGATIVE_INFINITY, 0.2, 0.3}, 1));
        add(c, g, "learn(P with 1e101 > MAX_MAGNITUDE)", "perception 0", IAE,
                f -> f.trained().learn(new double[] {1e101, 0.2, 0.3}, 1));
        add(c, g, "learn(P with -Double.MAX_VALUE)", "perception 1", IAE,
                f -> f.trained().learn(new double[] {0.1, -Double.MAX_VALUE, 0.3}, 1));
        add(c, g, "learn(P, NaN)", "oracle", IAE, f -> f.trained().learn(P, Double.NaN));
        add(c, g, "learn(P, +Inf)", "oracle", IAE, f -> f.trained().learn(P, Double.POSITIVE_INFINITY));
        add(c, g, "learn(P, 1e101)", "oracle", IAE, f -> f.trained().learn(P, 1e101));
        add(c, g, "learn(P, oracle of 2)", "oracle", IAE, f -> f.trained().learn(P, new double[] {1, 2}));
        add(c, g, "learn(P, oracle of 0)", "oracle", IAE, f -> f.trained().learn(P, new double[0]));
        add(c, g, "learn(P, null oracle)", "oracle", IAE, f -> f.trained().learn(P, (double[]) null));
        add(c, g, "learn(P, {NaN})", "oracle", IAE, f -> f.trained().learn(P, new double[] {Double.NaN}));
        add(c, g, "2 outputs: learn(P, one value)", "outputs", ISE, f -> f.multi().learn(new double[] {0.1, 0.2}, 1));
        add(c, g, "2 outputs: learn(P, {1, NaN})", "oracle 1", IAE,
                f -> f.multi().learn(new double[] {0.1, 0.2}, new double[] {1, Double.NaN}));
        add(c, g, "2 outputs: learn(P, {1, -1e200})", "oracle 1", IAE,
                f -> f.multi().learn(new double[] {0.1, 0.2}, new double[] {1, -1e200}));
    }

    private static void exploit(List<Case> c) {
        String g = "exploit";
        add(c, g, "predict(P of 2)", "perceptions", IAE, f -> f.trained().predict(new double[] {0.1, 0.2}));
        add(c, g, "predict(P of 4)", "perceptions", IAE, f -> f.trained().predict(new double[] {0.1, 0.2, 0.3, 0.4}));
        add(c, g, "predict(null)", "perceptions", IAE, f -> f.trained().predict(null));
        add(c, g, "predict(P with NaN)", "perception 0", IAE, f -> f.trained().predict(new double[] {Double.NaN, 0, 0}));
        add(c, g, "predict before anything learnt", "learnt", ISE, f -> f.empty().predict(P));
        add(c, g, "2 outputs: predict(P)", "predictAll", ISE, f -> f.multi().predict(new double[] {0.1, 0.2}));
        add(c, g, "predictAll(P of 1)", "perceptions", IAE, f -> f.multi().predictAll(new double[] {0.1}));
        add(c, g, "predictAll(P with Inf)", "perception 1", IAE,
                f -> f.multi().predictAll(new double[] {0.1, Double.POSITIVE_INFINITY}));
        add(c, g, "predictAll before anything learnt", "learnt", ISE, f -> f.empty().predictAll(P));
        add(c, g, "exploitFull(P of 2)", "perceptions", IAE, f -> f.trained().exploitFull(new double[] {0.1, 0.2}));
        add(c, g, "exploit index 3 of 3", "givenIndices", IAE,
                f -> f.trained().exploit(new int[] {3}, new double[] {0.1}));
        add(c, g, "exploit index -1", "givenIndices", IAE,
                f -> f.trained().exploit(new int[] {-1}, new double[] {0.1}));
        add(c, g, "exploit repeated indices", "givenIndices", IAE,
                f -> f.trained().exploit(new int[] {0, 0}, new double[] {0.1, 0.2}));
        add(c, g, "exploit lengths 2 and 1", "givenValues", IAE,
                f -> f.trained().exploit(new int[] {0, 1}, new double[] {0.1}));
        add(c, g, "exploit no index", "givenIndices", IAE, f -> f.trained().exploit(new int[0], new double[0]));
        add(c, g, "exploit NaN value", "NaN", IAE, f -> f.trained().exploit(new int[] {1}, new double[] {Double.NaN}));
        add(c, g, "exploit null indices", "givenIndices", IAE, f -> f.trained().exploit(null, new double[] {0.1}));
        add(c, g, "exploit before anything learnt", "learnt", ISE,
                f -> f.empty().exploit(new int[] {0}, new double[] {0.1}));
        add(c, g, "exploitAsOriginal index 5", "givenIndices", IAE,
                f -> f.trained().exploitAsOriginal(new int[] {5}, new double[] {0.1}));
        add(c, g, "exploitAsOriginal repeated indices", "givenIndices", IAE,
                f -> f.trained().exploitAsOriginal(new int[] {1, 1}, new double[] {0.1, 0.2}));
        add(c, g, "exploitAsOriginal Inf value", "finite", IAE,
                f -> f.trained().exploitAsOriginal(new int[] {0}, new double[] {Double.NEGATIVE_INFINITY}));
        add(c, g, "exploitAsOriginal before anything learnt", "learnt", ISE,
                f -> f.empty().exploitAsOriginal(new int[] {0}, new double[] {0.1}));
    }

    private static ContextSnapshot first(Fixture f) {
        return f.trained().snapshot().contexts().get(0);
    }

    private static void snapshot(List<Case> c) {
        String g = "snapshot";
        add(c, g, "ContextSnapshot.predict(P of 2)", "perceptions", IAE, f -> first(f).predict(new double[] {0.1, 0.2}));
        add(c, g, "ContextSnapshot.predict(P of 4)", "perceptions", IAE,
                f -> first(f).predict(new double[] {0.1, 0.2, 0.3, 0.4}));
        add(c, g, "ContextSnapshot.predict(output 1 of 1)", "output", IAE, f -> first(f).predict(1, P));
        add(c, g, "ContextSnapshot.start(3)", "index", IAE, f -> first(f).start(3));
        add(c, g, "ContextSnapshot.coefficients(-1)", "output", IAE, f -> first(f).coefficients(-1));
    }

    private static void listeners(List<Case> c) {
        String g = "listener";
        double[] p = {0.31, 0.62, 0.93};
        double o = Fixture.smooth(p);
        c.add(new Case(g, "learn from onCycleEnd", "listener", ISE, f -> withListener(f, new LearnerListener() {
            @Override
            public void onCycleEnd(long cycle) {
                f.trained().learn(P, 1);
            }
        }, p, o), copy -> copy.learn(p, o)));
        c.add(new Case(g, "learn from onJudged", "listener", ISE, f -> withListener(f, new LearnerListener() {
            @Override
            public void onJudged(long contextId, boolean good, double error) {
                f.trained().learn(P, 1);
            }
        }, p, o), copy -> copy.learn(p, o)));
        c.add(new Case(g, "listener throwing from onCycleEnd", "boom", IllegalStateException.class,
                f -> withListener(f, new LearnerListener() {
                    @Override
                    public void onCycleEnd(long cycle) {
                        throw new IllegalStateException("boom from a listener");
                    }
                }, p, o), copy -> copy.learn(p, o)));
        add(c, g, "addListener(null)", "listener", IAE, f -> f.trained().addListener(null));
    }

    private static void withListener(Fixture f, LearnerListener l, double[] p, double o) {
        f.trained().addListener(l);
        try {
            f.trained().learn(p, o);
        } finally {
            f.trained().removeListener(l);
        }
    }

    private static void files(List<Case> c) {
        String g = "file";
        Class<IOException> io = IOException.class;
        add(c, g, "load a missing path", "missing.json", io, f -> LearnerFile.load(f.dir().resolve("missing.json")));
        add(c, g, "load a directory", "dirfile", io, f -> {
            Files.createDirectories(f.dir().resolve("dirfile"));
            LearnerFile.load(f.dir().resolve("dirfile"));
        });
        add(c, g, "load an empty file", "empty.json", io, f -> LearnerFile.load(write(f, "empty.json", "")));
        add(c, g, "load text that is not JSON", "text.json", io,
                f -> LearnerFile.load(write(f, "text.json", "hello, world\n")));
        add(c, g, "load JSON of another format", "format", io,
                f -> LearnerFile.load(write(f, "other.json", "{\"format\": \"something-else\", \"version\": 2}\n")));
        add(c, g, "load JSON of a future version", "version", io,
                f -> LearnerFile.load(write(f, "future.json", Files.readString(f.goodFile())
                        .replaceFirst("\"version\"\\s*:\\s*2", "\"version\": 9"))));
        add(c, g, "load half of a file", "half.json", io, f -> {
            byte[] all = Files.readAllBytes(f.goodFile());
            Path half = f.dir().resolve("half.json");
            Files.write(half, Arrays.copyOf(all, all.length / 2));
            LearnerFile.load(half);
        });
        add(c, g, "read(file, 5) of a 3-perception file", "perceptions", io, f -> LearnerFile.read(f.goodFile(), 5));
        add(c, g, "read(file, 0)", "expectedPerceptions", IAE, f -> LearnerFile.read(f.goodFile(), 0));
        add(c, g, "save into a file's child", "good.json", io,
                f -> LearnerFile.save(f.trained(), f.goodFile().resolve("child.json")));
        add(c, g, "save(null, path)", "learner", IAE, f -> LearnerFile.save(null, f.dir().resolve("x.json")));
    }

    private static Path write(Fixture f, String name, String text) throws IOException {
        Path file = f.dir().resolve(name);
        Files.writeString(file, text, StandardCharsets.UTF_8);
        return file;
    }

    private static void csv(List<Case> c) {
        String g = "csv";
        Class<InvalidTableException> bad = InvalidTableException.class;
        add(c, g, "empty CSV", "empty", bad, f -> table(""));
        add(c, g, "header only", "no row", bad, f -> table("x,y\n"));
        add(c, g, "a row of 3 cells for 2 columns", "line 3", bad, f -> table("x,y\n1,2\n1,2,3\n"));
        add(c, g, "a cell that is not a number", "abc", bad, f -> table("x,y\n1,abc\n"));
        add(c, g, "a NaN cell", "NaN", bad, f -> table("x,y\n1,NaN\n"));
        add(c, g, "an infinite cell", "Infinity", bad, f -> table("x,y\n1,Infinity\n"));
        add(c, g, "an empty cell", "y", bad, f -> table("x,y\n1,\n"));
        add(c, g, "a repeated column name", "x", bad, f -> table("x,x\n1,2\n"));
        add(c, g, "a blank column name", "column", bad, f -> table("x,\n1,2\n"));
        add(c, g, "read a missing CSV path", "nothere.csv", IOException.class,
                f -> CsvTables.read(f.dir().resolve("nothere.csv")));
        add(c, g, "read a directory as CSV", "csvdir", IOException.class, f -> {
            Files.createDirectories(f.dir().resolve("csvdir"));
            CsvTables.read(f.dir().resolve("csvdir"));
        });
    }

    private static void table(String text) throws IOException {
        CsvTables.read(new StringReader(text), "bad.csv");
    }

    private static void arm(List<Case> c) {
        String g = "arm";
        add(c, g, "PlanarArm.equalSegments(0, 50)", "joints", IAE, f -> PlanarArm.equalSegments(0, 50));
        add(c, g, "PlanarArm.equalSegments(3, 0)", "totalLength", IAE, f -> PlanarArm.equalSegments(3, 0));
        add(c, g, "PlanarArm.equalSegments(3, NaN)", "totalLength", IAE, f -> PlanarArm.equalSegments(3, Double.NaN));
        add(c, g, "new PlanarArm({1, -1})", "segmentLengths[1]", IAE, f -> new PlanarArm(new double[] {1, -1}));
        add(c, g, "new PlanarArm({1, 0})", "segmentLengths[1]", IAE, f -> new PlanarArm(new double[] {1, 0}));
        add(c, g, "new PlanarArm({})", "segmentLengths", IAE, f -> new PlanarArm(new double[0]));
        add(c, g, "InverseKinematicsTask of 1 joint", "joints", IAE,
                f -> new InverseKinematicsTask(PlanarArm.equalSegments(1, 50)));
        add(c, g, "ArmTask.planar(1)", "joints", IAE, f -> ArmTask.planar(1));
        add(c, g, "ArmTask.planar(0)", "joints", IAE, f -> ArmTask.planar(0));
        add(c, g, "new SpatialArm(0, 50)", "joints", IAE, f -> new SpatialArm(0, 50));
        add(c, g, "new SpatialArm(3, -1)", "totalLength", IAE, f -> new SpatialArm(3, -1));
        add(c, g, "PlanarArm.endEffector(angles of 2 for 3 joints)", "angles", IAE,
                f -> PlanarArm.equalSegments(3, 50).endEffector(new double[] {0, 0}));
    }

    private static void reach(List<Case> c) {
        String g = "reach";
        add(c, g, "ReachSettings damping(-1)", "damping", IAE, f -> ReachSettings.builder().damping(-1));
        add(c, g, "ReachSettings damping(NaN)", "damping", IAE, f -> ReachSettings.builder().damping(Double.NaN));
        add(c, g, "ReachSettings candidates(0)", "candidates", IAE, f -> ReachSettings.builder().candidates(0));
        add(c, g, "ReachSettings errorScale(0)", "errorScale", IAE, f -> ReachSettings.builder().errorScale(0));
        add(c, g, "ReachSettings errorScale(NaN)", "errorScale", IAE,
                f -> ReachSettings.builder().errorScale(Double.NaN));
        add(c, g, "ReachSettings attempts(0)", "attempts", IAE, f -> ReachSettings.builder().attempts(0));
        add(c, g, "ReachSettings tolerance(-1)", "tolerance", IAE, f -> ReachSettings.builder().tolerance(-1));
        add(c, g, "ReachSettings tolerance(Inf)", "tolerance", IAE,
                f -> ReachSettings.builder().tolerance(Double.POSITIVE_INFINITY));
        add(c, g, "FitSettings neighbors 1", "neighbors", IAE, f -> new FitSettings(1, 0.5, 1e-3));
        add(c, g, "FitSettings bandwidth 0", "bandwidth", IAE, f -> new FitSettings(16, 0, 1e-3));
        add(c, g, "FitSettings ridge NaN", "ridge", IAE, f -> new FitSettings(16, 0.5, Double.NaN));
        add(c, g, "Reacher.builder(0, 2)", "joints", IAE, f -> Reacher.builder(0, 2));
        add(c, g, "Reacher.builder(3, 0)", "taskDimension", IAE, f -> Reacher.builder(3, 0));
        add(c, g, "Reacher.learn(posture of 2 for 3 joints)", "posture", IAE,
                f -> Reacher.builder(3, 2).build().learn(new double[] {0, 0}, new double[] {1, 1}));
        add(c, g, "Reacher.learn(position with NaN)", "position", IAE,
                f -> Reacher.builder(3, 2).build().learn(new double[] {0, 0, 0}, new double[] {1, Double.NaN}));
        add(c, g, "Reacher learnerOptions changing the perceptions", "perceptions", IAE,
                f -> Reacher.builder(3, 2).learnerOptions(k -> k.toBuilder().perceptions(4).build()).build());
        add(c, g, "Reacher learnerOptions giving no configuration", "options", IAE,
                f -> Reacher.builder(3, 2).learnerOptions(k -> null).build());
        add(c, g, "Reacher learnerOptions(null)", "learnerOptions", NPE, f -> Reacher.builder(3, 2).learnerOptions(null));
    }

    private static void cli(List<Case> c) {
        String g = "cli";
        String tiny = " --joints 2 --train 20 --exploit 5 --episodes 1 -q";
        cliCase(c, "sweep --bogus", "--bogus", "sweep --out OUT --bogus" + tiny);
        cliCase(c, "sweep --joints 0", "joints", "sweep --out OUT --train 20 --joints 0");
        cliCase(c, "sweep --joints 2,x", "joints", "sweep --out OUT --train 20 --joints 2,x");
        cliCase(c, "sweep --precision 2", "precision", "sweep --out OUT --precision 2" + tiny);
        cliCase(c, "sweep --neighborhood -1", "neighborhood", "sweep --out OUT --neighborhood -1" + tiny);
        cliCase(c, "sweep --episodes 0", "episodes", "sweep --out OUT --joints 2 --train 20 --episodes 0");
        cliCase(c, "sweep --threads 0", "threads", "sweep --out OUT --threads 0" + tiny);
        cliCase(c, "sweep --shard 3/2", "shard", "sweep --out OUT --shard 3/2" + tiny);
        cliCase(c, "sweep --shard half", "shard", "sweep --out OUT --shard half" + tiny);
        cliCase(c, "sweep --train 0", "train", "sweep --out OUT --joints 2 --exploit 5 --episodes 1 --train 0");
        cliCase(c, "sweep --endogenous-weight 1", "endogenous", "sweep --out OUT --endogenous-weight 1" + tiny);
        cliCase(c, "sweep --attempts -1", "attempts", "sweep --out OUT --attempts -1" + tiny);
        cliCase(c, "sweep --exploitation newton", "exploitation", "sweep --out OUT --exploitation newton" + tiny);
        cliCase(c, "sweep --out into a file", "not a directory", "sweep --out FILE" + tiny);
        cliCase(c, "sweep --out under /proc", "/proc/x", "sweep --out /proc/x" + tiny);
        cliCase(c, "run --attempts 1 (paper)", "attempts", "run --attempts 1" + tiny);
        cliCase(c, "run --exploitation newton", "exploitation", "run --exploitation newton" + tiny);
        cliCase(c, "run --joints 1", "joints", "run --joints 1 --train 20 --exploit 5 --episodes 1");
        cliCase(c, "compare --methods newton", "newton", "compare --out OUT --methods newton" + tiny);
        cliCase(c, "compare --out into a file", "not a directory", "compare --out FILE" + tiny);
        cliCase(c, "compare --attempts 0 with closed-loop only", "attempts",
                "compare --out OUT --methods closed-loop --attempts 0" + tiny);
        cliCase(c, "merge of a missing shard", "nowhere", "merge --out OUT nowhere");
        cliCase(c, "figures with no --in", "--in", "figures");
        cliCase(c, "predict --model missing.json", "missing.json", "predict --model MISSING --goal 1,1");
        cliCase(c, "predict --model a directory", "modeldir", "predict --model MODELDIR --goal 1,1");
        cliCase(c, "an unknown command", "nosuchcommand", "nosuchcommand");
        cliCase(c, "demo --threads 0", "threads", "demo --out OUT --threads 0 -q");
        outputs(c, tiny);
        bounds(c, tiny);
    }

    /** Values beyond what a learner takes or the machine holds, refused before the work. */
    private static void bounds(List<Case> c, String tiny) {
        cliCase(c, "run --joints 1000000000", "joints", "run --joints 1000000000 --train 20 --exploit 5 --episodes 1");
        cliCase(c, "run --joints 100000", "joints", "run --joints 100000 --train 20 --exploit 5 --episodes 1");
        cliCase(c, "run --episodes 1000000000", "episodes", "run --joints 2 --train 20 --exploit 5 --episodes 1000000000");
        cliCase(c, "sweep --arm-length 1e308", "arm_length", "sweep --out OUT --arm-length 1e308" + tiny);
        cliCase(c, "sweep --exploit 1000000000", "--exploit", "sweep --out OUT --joints 2 --train 20 --episodes 1"
                + " --exploit 1000000000");
        cliCase(c, "run --train 1000000000", "--train", "run --joints 2 --exploit 5 --episodes 1 --train 1000000000");
        add(c, "cli", "learn from a table holding 1e101", "line 3", CliRefusal.class, f -> {
            Path data = Files.writeString(f.dir().resolve("huge.csv"), "x,y\n0.1,0.2\n0.5,1e101\n0.7,0.3\n");
            cnl(f, "learn --data " + data + " --inputs x --outputs y --save-model " + f.dir().resolve("huge.json"));
        });
        add(c, "cli", "predict a query holding 1e308", "line 3", CliRefusal.class, f -> {
            Path query = Files.writeString(f.dir().resolve("huge-query.csv"), "x\n0.1\n1e308\n");
            cnl(f, "predict --model " + tableModel(f) + " --data " + query + " --out " + f.dir().resolve("p.csv"));
        });
        add(c, "cli", "predict --goal 1e308,0", "--goal", CliRefusal.class, f -> {
            Path models = f.dir().resolve("arm-models");
            if (!Files.exists(models)) {
                ran(f, "run --save-model " + models + tiny);
            }
            cnl(f, "predict --model " + models.resolve("model-2j-e0.json") + " --goal 1e308,0");
        });
        add(c, "cli", "sweep resumed over a row whose mean_error was edited to NaN", "mean_error", CliRefusal.class,
                f -> {
                    Path out = f.dir().resolve("edited-sweep");
                    ran(f, "sweep --out " + out + tiny);
                    Path rows = out.resolve("episodes.csv");
                    List<String> lines = new ArrayList<>(Files.readAllLines(rows));
                    String[] fields = lines.get(1).split(",", -1);
                    fields[Arrays.asList(lines.get(0).split(",")).indexOf("mean_error")] = "NaN";
                    lines.set(1, String.join(",", fields));
                    Files.write(rows, lines);
                    cnl(f, "sweep --out " + out + tiny);
                });
    }

    /** Outputs that would escape their directory, overwrite an input or another command's files. */
    private static void outputs(List<Case> c, String tiny) {
        add(c, "cli", "sweep --out holding a symlinked .cnl-lock", "symbolic link", CliRefusal.class, f -> {
            Path out = scratch(f, "linked-lock");
            Files.createSymbolicLink(out.resolve(".cnl-lock"), precious(f, "precious-lock.txt"));
            cnl(f, "sweep --out " + out + tiny);
        });
        add(c, "cli", "sweep --out holding a dangling symlink episodes.csv", "symbolic link", CliRefusal.class, f -> {
            Path out = scratch(f, "dangling");
            Files.createSymbolicLink(out.resolve("episodes.csv"), f.dir().resolve("outside.csv"));
            cnl(f, "sweep --out " + out + tiny);
        });
        add(c, "cli", "sweep --out a user's non-empty directory", "not empty", CliRefusal.class, f -> {
            Path out = scratch(f, "users");
            Files.writeString(out.resolve("summary.csv"), "a user's summary\n");
            cnl(f, "sweep --out " + out + tiny);
        });
        add(c, "cli", "demo --out a sweep's directory", "another plan", CliRefusal.class, f -> {
            Path out = f.dir().resolve("a-sweep");
            ran(f, "sweep --out " + out + tiny);
            cnl(f, "demo --out " + out + " -q");
        });
        add(c, "cli", "run --save-model a sweep's directory", "holds the rows", CliRefusal.class, f -> {
            Path out = f.dir().resolve("a-sweep-for-models");
            ran(f, "sweep --out " + out + tiny);
            cnl(f, "run --save-model " + out + tiny);
        });
        cliCase(c, "sweep --out under a missing directory", "does not exist", "sweep --out OUT/typo/dir" + tiny);
        add(c, "cli", "learn --save-model the --data file", "is also --data", CliRefusal.class, f -> {
            Path data = table(f, "learn-data.csv");
            cnl(f, "learn --data " + data + " --inputs x --outputs y --save-model " + data);
        });
        add(c, "cli", "learn --save-model a file another learn is saving", "in use", CliRefusal.class, f -> {
            Path model = f.dir().resolve("being-saved.json");
            try (var saving = lockBeside(model)) {
                cnl(f, "learn --data " + table(f, "locked-data.csv") + " --inputs x --outputs y --save-model " + model);
            }
        });
        add(c, "cli", "predict --out the --model file", "is also --model", CliRefusal.class, f -> {
            Path model = tableModel(f);
            cnl(f, "predict --model " + model + " --data " + table(f, "query.csv") + " --out " + model);
        });
        add(c, "cli", "predict --out into a missing directory", "does not exist", CliRefusal.class, f -> {
            Path model = tableModel(f);
            cnl(f, "predict --model " + model + " --data " + table(f, "query.csv") + " --out "
                    + f.dir().resolve("typo").resolve("p.csv"));
        });
        add(c, "cli", "merge of a shard a running sweep holds", "in use", CliRefusal.class, f -> {
            Path shard = f.dir().resolve("running-shard");
            ran(f, "sweep --out " + shard + tiny);
            try (var running = lockDirectory(shard)) {
                cnl(f, "merge --out " + f.dir().resolve("merged") + " " + shard);
            }
        });
    }

    private static Path scratch(Fixture f, String name) throws IOException {
        return Files.createDirectories(f.dir().resolve(name));
    }

    private static Path precious(Fixture f, String name) throws IOException {
        return Files.writeString(f.dir().resolve(name), "a user's file\n");
    }

    private static Path table(Fixture f, String name) throws IOException {
        StringBuilder b = new StringBuilder("x,y\n");
        for (int i = 0; i < 40; i++) {
            b.append(i / 40.0).append(',').append(i * i / 1600.0).append('\n');
        }
        return Files.writeString(f.dir().resolve(name), b.toString());
    }

    private static Path tableModel(Fixture f) throws Exception {
        Path model = f.dir().resolve("table-model.json");
        if (!Files.exists(model)) {
            ran(f, "learn --data " + table(f, "model-data.csv") + " --inputs x --outputs y --save-model " + model);
        }
        return model;
    }

    /** Holds a file's lock ({@code .<name>.cnl-lock} beside it) as another {@code cnl learn} saving it would. */
    private static java.io.Closeable lockBeside(Path file) throws IOException {
        return lock(file.resolveSibling("." + file.getFileName() + ".cnl-lock"));
    }

    /** Holds a directory's lock ({@code .cnl-lock} in it) as a running sweep would. */
    private static java.io.Closeable lockDirectory(Path dir) throws IOException {
        return lock(dir.resolve(".cnl-lock"));
    }

    private static java.io.Closeable lock(Path lockFile) throws IOException {
        java.nio.channels.FileChannel channel = java.nio.channels.FileChannel.open(lockFile,
                java.nio.file.StandardOpenOption.CREATE, java.nio.file.StandardOpenOption.WRITE);
        channel.lock();
        return channel;
    }

    /** Runs a command line that must succeed. */
    private static void ran(Fixture f, String args) {
        StringWriter err = new StringWriter();
        CommandLine cl = CnlCommand.commandLine();
        cl.setOut(new PrintWriter(new StringWriter(), true));
        cl.setErr(new PrintWriter(err, true));
        int code = cl.execute(args.split(" "));
        if (code != 0) {
            throw new IllegalStateException("setup '" + args + "' exited " + code + ": " + err);
        }
    }

    private static void cliCase(List<Case> c, String name, String names, String args) {
        add(c, "cli", name, names, CliRefusal.class, f -> cnl(f, args));
    }

    /** Runs the command line in-process; throws {@link CliRefusal} if it exits 2 with one line on stderr. */
    private static void cnl(Fixture f, String args) throws Exception {
        Path file = f.dir().resolve("FILE");
        Files.writeString(file, "x");
        String[] words = args.replace("OUT", f.outDir().toString()).replace("FILE", file.toString())
                .replace("MISSING", f.dir().resolve("missing.json").toString())
                .replace("MODELDIR", Files.createDirectories(f.dir().resolve("modeldir")).toString()).split(" ");
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        CommandLine cl = CnlCommand.commandLine();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int code = cl.execute(words);
        List<String> lines = err.toString().lines().toList();
        if (code == CnlCommand.USAGE && lines.size() == 1 && out.toString().isEmpty()) {
            throw new CliRefusal(lines.get(0));
        }
        throw new IllegalStateException("exit " + code + ", " + lines.size() + " stderr lines: "
                + String.join(" | ", lines));
    }
}
