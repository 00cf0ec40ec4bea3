package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.persist.InvalidLearnerFileException;
import io.github.cnl.persist.InvalidLearnerFileException.Reason;
import io.github.cnl.persist.LearnerFile;
import io.github.cnl.tasks.LearningTask;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.arm.ArmModel;
import io.github.cnl.tasks.arm.ArmModelFile;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.arm.LearnerInverseModel;
import io.github.cnl.tasks.chain.ChainTask;
import io.github.cnl.core.ContextLearner;
import java.io.IOException;
import java.lang.reflect.RecordComponent;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.function.UnaryOperator;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A reacher saved and loaded: it answers bit for bit as the saved one, in the open and the closed
 * loop, learns on as it would have, and a file that is damaged, of another kind or whose parts are
 * out of range is refused naming the part.
 */
class ReacherFileTest {

    private static final LearnerInverseModel.Parameters PAPER = new LearnerInverseModel.Parameters(0.03, 0, 1, 0.1, 5);

    @TempDir
    Path dir;

    /** A reacher of the task, trained on babbled postures, then reaching a few goals in its closed loop. */
    private static ReacherModel trained(LearningTask task, Reacher reacher, int situations, long seed) {
        ReacherModel model = new ReacherModel(reacher, task);
        VectorSource babble = task.exploration(new SeededRandom(seed));
        World world = model.world();
        for (int i = 0; i < situations; i++) {
            double[] q = babble.next();
            reacher.learn(q, world.execute(q));
        }
        ClosedLoop loop = model.closedLoop(reacher.reachSettings());
        VectorSource goals = task.goals(new SeededRandom(seed + 1));
        for (int g = 0; g < 3; g++) {
            loop.reach(goals.next());
        }
        return model;
    }

    private ReacherModel roundTrip(ReacherModel model) throws IOException {
        Path file = dir.resolve("reacher-" + model.task().description().task() + ".json");
        ReacherFile.write(file, model);
        return ReacherFile.read(file);
    }

    /** Asks both the same goals, open then closed loop, and compares every answer bit for bit. */
    private void assertSameReacher(ReacherModel expected, ReacherModel actual, long goalSeed) throws IOException {
        assertEquals(expected.task(), actual.task());
        VectorSource goals = expected.task().goals(new SeededRandom(goalSeed));
        List<double[]> asked = new java.util.ArrayList<>();
        for (int g = 0; g < 8; g++) {
            asked.add(goals.next());
        }
        for (double[] goal : asked) {
            assertArrayEquals(expected.reacher().openLoop().solve(goal), actual.reacher().openLoop().solve(goal));
        }
        ReachSettings settings = expected.reacher().reachSettings().toBuilder().attempts(4).build();
        ClosedLoop a = expected.closedLoop(settings);
        ClosedLoop b = actual.closedLoop(settings);
        for (double[] goal : asked) {
            ReachResult ra = a.reach(goal);
            ReachResult rb = b.reach(goal);
            assertEquals(ra.executions(), rb.executions());
            assertArrayEquals(ra.errors(), rb.errors());
            assertArrayEquals(ra.landings(), rb.landings());
            assertArrayEquals(ra.posture(), rb.posture());
        }
        if (expected.reacher().inverseLearner().isPresent()) {
            assertArrayEquals(expected.reacher().inverseLearner().get().solve(asked.get(0)),
                    actual.reacher().inverseLearner().get().solve(asked.get(0)));
        }
        Path x = dir.resolve("expected.json");
        Path y = dir.resolve("actual.json");
        ReacherFile.write(x, expected);
        ReacherFile.write(y, actual);
        assertArrayEquals(Files.readAllBytes(x), Files.readAllBytes(y), "the same state after learning on");
    }

    @Test
    void aPlanarReacher_loaded_answersAndLearnsOnAsTheSavedOne() throws IOException {
        Reacher reacher = Reacher.builder(6, 2).inverseLearner(PAPER).forwardModel(ForwardModel.Settings.defaults(3))
                .reach(ReachSettings.builder().damping(2).attempts(3).errorScale(Double.POSITIVE_INFINITY).build())
                .build();
        ReacherModel saved = trained(ArmTask.planar(6), reacher, 400, 11);
        ReacherModel loaded = roundTrip(saved);
        assertEquals(saved.reacher().reachSettings(), loaded.reacher().reachSettings());
        assertEquals(saved.reacher().fitSettings(), loaded.reacher().fitSettings());
        assertEquals(saved.reacher().forwardModel().get().settings(), loaded.reacher().forwardModel().get().settings());
        assertEquals(400 + saved.reacher().situations() - 400, loaded.reacher().situations());
        assertSameReacher(saved, loaded, 12);
    }

    @Test
    void aSpatialReacherWithLearnerOptions_loaded_answersAndLearnsOnAsTheSavedOne() throws IOException {
        UnaryOperator<io.github.cnl.core.LearnerConfig> capped = c -> c.toBuilder().neighborhoodCap(5).build();
        Reacher reacher = Reacher.builder(4, 3).inverseLearner(PAPER).learnerOptions(capped)
                .fit(new FitSettings(10, 0.7, 1e-2)).build();
        ReacherModel saved = trained(ArmTask.spatial(4), reacher, 300, 21);
        ReacherModel loaded = roundTrip(saved);
        assertEquals(5, loaded.reacher().forwardModel().get().config().neighborhoodCap());
        assertSameReacher(saved, loaded, 22);
    }

    @Test
    void aRobotsReacherWithinItsLimits_loaded_answersAndLearnsOnAsTheSavedOne() throws IOException {
        ChainTask panda = ChainTask.bundled("panda", null);
        Reacher reacher = Reacher.builder(7, 3).limits(panda.limits())
                .forwardModel(new ForwardModel.Settings(0.03, 0, 0.01, io.github.cnl.tasks.arm.AngleUnit.RADIAN, 4))
                .reach(ReachSettings.builder().damping(0.1).build()).build();
        ReacherModel saved = trained(panda, reacher, 300, 31);
        ReacherModel loaded = roundTrip(saved);
        assertEquals(panda.limits(), loaded.reacher().limits().orElseThrow());
        assertEquals(panda.chain().jointNames(), loaded.jointNames());
        assertSameReacher(saved, loaded, 32);
    }

    @Test
    void aReacherOfSamplesAlone_hasNoLearner_andLoadsAsTheSavedOne() throws IOException {
        Reacher reacher = Reacher.builder(5, 2).jacobians(Reacher.JacobianSource.SAMPLES).build();
        ReacherModel saved = trained(ArmTask.planar(5), reacher, 200, 41);
        LearnerFile.Contents contents = ReacherFile.contents(saved);
        assertTrue(contents.learners().isEmpty() && contents.learner() == null);
        ReacherModel loaded = roundTrip(saved);
        assertEquals(Reacher.JacobianSource.SAMPLES, loaded.reacher().jacobianSource());
        assertSameReacher(saved, loaded, 42);
    }

    @Test
    void aReacherOfAChainsStructure_loadsAsTheSavedOne() throws IOException {
        ChainTask robot = ChainTask.bundled("ur5e", null);
        Reacher reacher = Reacher.builder(robot.chain().joints(), 3).jacobians(Reacher.JacobianSource.CHAIN).limits(robot.limits())
                .reach(ReachSettings.builder().damping(0.1).build()).build();
        ReacherModel saved = trained(robot, reacher, 300, 51);
        ReacherModel loaded = roundTrip(saved);
        assertEquals(Reacher.JacobianSource.CHAIN, loaded.reacher().jacobianSource());
        assertSameReacher(saved, loaded, 52);
    }

    @Test
    void aReacherThatLearntNothing_savesAndLoads() throws IOException {
        ReacherModel empty = new ReacherModel(Reacher.builder(3, 2).build(), ArmTask.planar(3));
        ReacherModel loaded = roundTrip(empty);
        assertEquals(0, loaded.reacher().situations());
        assertEquals(0, loaded.reacher().forwardModel().get().learningCycles());
    }

    @Test
    void aDamagedFile_isRefused() throws IOException {
        Path file = dir.resolve("r.json");
        ReacherFile.write(file, trained(ArmTask.planar(3), Reacher.builder(3, 2).build(), 50, 1));
        String text = Files.readString(file);
        int at = text.indexOf("\"reach.damping\" : \"3.0\"");
        assertTrue(at > 0, text.substring(0, 400));
        Files.writeString(file, text.replace("\"reach.damping\" : \"3.0\"", "\"reach.damping\" : \"2.0\""));
        InvalidLearnerFileException e = assertThrows(InvalidLearnerFileException.class, () -> ReacherFile.read(file));
        assertEquals(Reason.CHECKSUM_MISMATCH, e.reason());
    }

    @Test
    void filesOfAnotherKind_areRefusedEitherWay() throws IOException {
        Path reacherFile = dir.resolve("r.json");
        ReacherFile.write(reacherFile, trained(ArmTask.planar(3), Reacher.builder(3, 2).build(), 20, 1));
        InvalidLearnerFileException asArm = assertThrows(InvalidLearnerFileException.class,
                () -> ArmModelFile.read(reacherFile));
        assertEquals(Reason.WRONG_KIND, asArm.reason());
        assertEquals(reacherFile + " is a learner file of kind \"reacher\", not an arm model (kind \"learner\")",
                asArm.getMessage());
        assertEquals(Reason.WRONG_KIND, assertThrows(InvalidLearnerFileException.class,
                () -> LearnerFile.load(reacherFile)).reason());
        Path armFile = dir.resolve("arm.json");
        ArmTask task = ArmTask.planar(3);
        ContextLearner learner = new ContextLearner(io.github.cnl.core.LearnerConfig.builder().perceptions(4).build());
        ArmModelFile.write(armFile, new ArmModel(learner, task));
        InvalidLearnerFileException asReacher = assertThrows(InvalidLearnerFileException.class,
                () -> ReacherFile.read(armFile));
        assertEquals(Reason.WRONG_KIND, asReacher.reason());
        assertEquals(armFile + " is a learner file of kind \"learner\", not a saved reacher (kind \"reacher\")",
                asReacher.getMessage());
    }

    /** The contents of a small saved reacher with an inverse learner and limits, to edit. */
    private static LearnerFile.Contents contents() {
        ArmTask task = ArmTask.planar(3);
        Reacher reacher = Reacher.builder(3, 2).inverseLearner(PAPER)
                .limits(new io.github.cnl.tasks.arm.JointLimits(new double[] {-3, -2, -1}, new double[] {3, 2, 1}))
                .build();
        return ReacherFile.contents(trained(task, reacher, 30, 7));
    }

    /** Writes edited contents (with a checksum of the edit) and expects a refusal ending with the message. */
    private void assertRefused(LearnerFile.Contents edited, Reason reason, String ending) throws IOException {
        Path file = dir.resolve("edited.json");
        LearnerFile.write(edited, file);
        InvalidLearnerFileException e = assertThrows(InvalidLearnerFileException.class, () -> ReacherFile.read(file));
        assertEquals(reason, e.reason(), e.getMessage());
        assertTrue(e.getMessage().startsWith(file.toString()) && e.getMessage().endsWith(ending), e.getMessage());
    }

    private static LearnerFile.Contents withSettings(LearnerFile.Contents c, Map<String, String> settings) {
        return new LearnerFile.Contents(c.kind(), c.learner(), c.task(), settings, c.learners(), c.tables());
    }

    private static LearnerFile.Contents withSetting(LearnerFile.Contents c, String key, String value) {
        Map<String, String> settings = new HashMap<>(c.settings());
        if (value == null) {
            settings.remove(key);
        } else {
            settings.put(key, value);
        }
        return withSettings(c, settings);
    }

    @Test
    void everyComponentOfEverySettingsRecord_isSaved_andAMissingOneIsRefusedByName() throws IOException {
        LearnerFile.Contents c = contents();
        for (var record : Map.of("reach", ReachSettings.class, "fit", FitSettings.class, "forward",
                ForwardModel.Settings.class).entrySet()) {
            for (RecordComponent component : record.getValue().getRecordComponents()) {
                String key = record.getKey() + "." + component.getName();
                assertTrue(c.settings().containsKey(key), key);
                assertRefused(withSetting(c, key, null), Reason.CORRUPTED, "settings." + key + " is missing");
            }
        }
    }

    @Test
    void settingsOutOfRange_areRefusedNamingTheFieldAndItsRange() throws IOException {
        LearnerFile.Contents c = contents();
        assertRefused(withSetting(c, "reach.damping", "-1.0"), Reason.CORRUPTED,
                "settings.reach: damping must be finite and >= 0, got -1.0");
        assertRefused(withSetting(c, "reach.candidates", "x"), Reason.CORRUPTED,
                "settings.reach.candidates must be an integer of type int, got \"x\"");
        assertRefused(withSetting(c, "reach.errorScale", " 2.5"), Reason.CORRUPTED,
                "settings.reach.errorScale must be a number of type double, got \" 2.5\"");
        assertRefused(withSetting(c, "fit.neighbors", "1"), Reason.CORRUPTED,
                "settings.fit: neighbors must be >= 2, got 1");
        assertRefused(withSetting(c, "forward.unit", "DEGREES"), Reason.CORRUPTED,
                "settings.forward.unit must be one of [RADIAN, CENTIRADIAN], got \"DEGREES\"");
        assertRefused(withSetting(c, "joints", "0"), Reason.CORRUPTED, "settings.joints must be in [1, 10000], got 0");
        assertRefused(withSetting(c, "jacobians", "KERNEL"), Reason.CORRUPTED,
                "settings.jacobians must be one of [CONTEXTS, SAMPLES, CHAIN], got \"KERNEL\"");
        assertRefused(withSetting(c, "reach.speed", "1"), Reason.CORRUPTED,
                "settings.reach.speed is not a setting of a reacher; its settings are joints, taskDimension, jacobians,"
                        + " fit.*, reach.* and, with Jacobians from the contexts, forward.*");
        assertRefused(withSetting(withSetting(c, "joints", "4"), "taskDimension", "2"), Reason.CORRUPTED,
                "learners.forward must have 4 perceptions and 2 outputs for this reacher, got 3 and 2");
    }

    @Test
    void learnersTablesAndTask_thatDoNotFit_areRefusedByName() throws IOException {
        LearnerFile.Contents c = contents();
        Map<String, io.github.cnl.core.LearnerState> learners = new HashMap<>(c.learners());
        learners.put("kernel", learners.get("forward"));
        assertRefused(new LearnerFile.Contents(c.kind(), null, c.task(), c.settings(), learners, c.tables()),
                Reason.CORRUPTED, "learners.kernel is not a learner of this reacher; its learners are forward and"
                        + " optionally inverse");
        learners = new HashMap<>(c.learners());
        learners.remove("forward");
        assertRefused(new LearnerFile.Contents(c.kind(), null, c.task(), c.settings(), learners, c.tables()),
                Reason.CORRUPTED, "learners.forward is missing");
        learners = new HashMap<>(c.learners());
        learners.put("inverse", learners.get("forward"));
        assertRefused(new LearnerFile.Contents(c.kind(), null, c.task(), c.settings(), learners, c.tables()),
                Reason.CORRUPTED, "learners.inverse must have 4 perceptions and 1 outputs for this reacher, got 3 and 2");

        Map<String, LearnerFile.Table> tables = new HashMap<>(c.tables());
        double[][] rows = tables.get("samples").rows();
        rows[2][4] = Double.NaN;
        tables.put("samples", new LearnerFile.Table(tables.get("samples").columns(), rows));
        assertRefused(new LearnerFile.Contents(c.kind(), null, c.task(), c.settings(), c.learners(), tables),
                Reason.CORRUPTED, "tables.samples row 2, column x2 must be finite, got NaN");
        tables = new HashMap<>(c.tables());
        tables.put("samples", new LearnerFile.Table(List.of("a", "b", "c", "d", "e"), new double[0][]));
        assertRefused(new LearnerFile.Contents(c.kind(), null, c.task(), c.settings(), c.learners(), tables),
                Reason.CORRUPTED, "tables.samples must have the columns [q1, q2, q3, x1, x2] (n = 3 joints, d = 2"
                        + " coordinates), got [a, b, c, d, e]");
        tables = new HashMap<>(c.tables());
        tables.put("limits", new LearnerFile.Table(List.of("lower", "upper"),
                new double[][] {{1, 0}, {-1, 1}, {-1, 1}}));
        assertRefused(new LearnerFile.Contents(c.kind(), null, c.task(), c.settings(), c.learners(), tables),
                Reason.CORRUPTED, "tables.limits: joint 0: lower must be < upper, got [1.0, 0.0]");
        tables = new HashMap<>(c.tables());
        tables.put("extra", tables.get("limits"));
        assertRefused(new LearnerFile.Contents(c.kind(), null, c.task(), c.settings(), c.learners(), tables),
                Reason.CORRUPTED, "tables.extra is not a table of a reacher; its tables are samples and optionally"
                        + " limits");

        Map<String, String> task = new HashMap<>(c.task());
        task.put("joints", "4");
        assertRefused(new LearnerFile.Contents(c.kind(), null, task, c.settings(), c.learners(), c.tables()),
                Reason.CORRUPTED, "the reacher has 3 joints and 2 coordinates, its task task=planar, joints=4,"
                        + " armLength=50, angleUnit=centiradian, goals=area 4 and 2");
        assertRefused(new LearnerFile.Contents(c.kind(), null, Map.of(), c.settings(), c.learners(), c.tables()),
                Reason.CORRUPTED, "is a saved reacher without its task: task is missing");
        assertRefused(new LearnerFile.Contents(c.kind(), null, Map.of("task", "table", "inputs", "a", "outputs", "b"),
                c.settings(), c.learners(), c.tables()), Reason.CORRUPTED, "a reacher's task must be an arm (planar, spatial) or a chain"
                + " (urdf), got task=table, inputs=a, outputs=b, order=shuffled");
    }

    @Test
    void aModelsTask_mustBeAnArmOrAChainOfTheReachersSize() {
        Reacher reacher = Reacher.builder(3, 2).build();
        IllegalArgumentException wrongSize = assertThrows(IllegalArgumentException.class,
                () -> new ReacherModel(reacher, ArmTask.spatial(3)));
        assertTrue(wrongSize.getMessage().startsWith("the reacher has 3 joints and 2 coordinates"),
                wrongSize.getMessage());
        assertEquals(List.of("theta1", "theta2", "theta3"), new ReacherModel(reacher, ArmTask.planar(3)).jointNames());
        assertEquals(List.of("x", "y"), new ReacherModel(reacher, ArmTask.planar(3)).coordinateNames());
        ChainTask ur5e = ChainTask.bundled("ur5e", null);
        ReacherModel robot = new ReacherModel(Reacher.builder(6, 3).build(), ur5e);
        assertEquals(2 * ur5e.chain().totalLength(), robot.reachable().diameter());
        assertEquals(List.of("x", "y", "z"), robot.coordinateNames());
        double[] q = {0.1, -0.2, 0.3, 0.4, -0.5, 0.6};
        assertArrayEquals(ur5e.chain().position(q), robot.world().execute(q));
    }
}
