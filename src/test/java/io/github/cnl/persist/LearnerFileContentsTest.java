package io.github.cnl.persist;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerState;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.persist.InvalidLearnerFileException.Reason;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A learner file as a container: several outputs, the task's entries, other learners and tables. */
class LearnerFileContentsTest {

    @TempDir
    Path dir;

    private static ContextLearner twoOutputs(long seed, int situations) {
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(3).outputs(2)
                .errorMargins(0.2, 0.05).precisionRange(0.1).neighborhoodMultiplier(3).seed(seed).build());
        teach(learner, new SeededRandom(seed + 1), situations);
        return learner;
    }

    private static void teach(ContextLearner learner, SeededRandom random, int situations) {
        for (int k = 0; k < situations; k++) {
            double[] p = {3 * random.nextDouble(), 3 * random.nextDouble(), 3 * random.nextDouble()};
            learner.learn(p, new double[] {Situations.f(p), 0.1 * p[0] * p[1] - 0.2 * p[2]});
        }
    }

    private static void assertSameLearner(LearnerState expected, LearnerState actual) {
        assertEquals(expected.config(), actual.config());
        assertEquals(expected.contexts(), actual.contexts());
        assertEquals(expected.statistics(), actual.statistics());
        assertArrayEquals(expected.randomState(), actual.randomState());
        LearnerFileTest.assertBits(expected.outputMin(), actual.outputMin());
        LearnerFileTest.assertBits(expected.outputMax(), actual.outputMax());
        LearnerFileTest.assertBits(expected.perceptionMin(), actual.perceptionMin());
        LearnerFileTest.assertBits(expected.perceptionMax(), actual.perceptionMax());
        LearnerFileTest.assertBits(expected.referenceSpans(), actual.referenceSpans());
    }

    @Test
    void twoOutputs_savedMidway_continueExactlyAsTheOriginal() throws IOException {
        ContextLearner original = twoOutputs(21, 300);
        Path file = dir.resolve("two.json");
        LearnerFile.save(original, file);
        ContextLearner loaded = LearnerFile.load(file);
        assertEquals(2, loaded.outputs());
        assertSameLearner(original.exportState(), loaded.exportState());
        teach(original, new SeededRandom(99), 300);
        teach(loaded, new SeededRandom(99), 300);
        assertSameLearner(original.exportState(), loaded.exportState());
        assertTrue(original.statistics().extensions() > 0 && original.statistics().endogenousKept() > 0
                && original.statistics().badPredictions() > 0, original.statistics().toString());
        double[] p = {1, 2, 0.5};
        assertArrayEquals(original.predictAll(p), loaded.predictAll(p));
        assertEquals(original.exploit(new int[] {0}, new double[] {2.5}), loaded.exploit(new int[] {0}, new double[] {2.5}));
    }

    private LearnerFile.Contents everything() {
        LearnerState main = twoOutputs(5, 80).exportState();
        ContextLearner forward = new ContextLearner(LearnerConfig.builder().perceptions(2).seed(6).build());
        forward.learn(new double[] {1, 2}, 3);
        LearnerFile.Table table = new LearnerFile.Table(List.of("θ1", "x \"quoted\"", "y"),
                new double[][] {{1, -0.0, Double.MIN_VALUE}, {Double.NaN, Double.POSITIVE_INFINITY, 1e-300}});
        return new LearnerFile.Contents(main, Map.of("task", "planar", "joints", "6", "note", "a\tb\n\"c\"\\"),
                Map.of("forward", forward.exportState()), Map.of("training", table, "empty",
                        new LearnerFile.Table(List.of("a"), new double[0][])));
    }

    @Test
    void contents_taskLearnersAndTables_roundTripExactly() throws IOException {
        LearnerFile.Contents contents = everything();
        Path file = dir.resolve("model.json");
        LearnerFile.write(contents, file);
        LearnerFile.Contents back = LearnerFile.readContents(file);
        assertSameLearner(contents.learner(), back.learner());
        assertEquals(contents.task(), back.task());
        assertEquals(List.of("joints", "note", "task"), List.copyOf(back.task().keySet()), "sorted by name");
        assertEquals(List.of("forward"), List.copyOf(back.learners().keySet()));
        assertSameLearner(contents.learners().get("forward"), back.learners().get("forward"));
        assertEquals(contents.tables(), back.tables());
        LearnerFile.Table training = back.tables().get("training");
        assertEquals(Double.doubleToRawLongBits(-0.0), Double.doubleToRawLongBits(training.value(0, 1)));
        assertTrue(Double.isNaN(training.column("θ1")[1]));
        assertSameLearner(contents.learner(), LearnerFile.read(file, 3));
        LearnerFile.write(back, dir.resolve("again.json"));
        assertEquals(Files.readString(file), Files.readString(dir.resolve("again.json")), "the same bytes again");
    }

    @Test
    void learnerAlone_writesNoOptionalSection() throws IOException {
        Path file = dir.resolve("alone.json");
        LearnerFile.write(twoOutputs(5, 20).exportState(), file);
        String text = Files.readString(file);
        assertTrue(!text.contains("\"task\"") && !text.contains("\"learners\"") && !text.contains("\"tables\""));
        LearnerFile.Contents back = LearnerFile.readContents(file);
        assertTrue(back.task().isEmpty() && back.learners().isEmpty() && back.tables().isEmpty());
    }

    @Test
    void layout_isNotContent_reindentedFileStillLoads() throws IOException {
        Path file = dir.resolve("model.json");
        LearnerFile.write(everything(), file);
        String compact = Files.readString(file).replace("\n", " ").replaceAll(" +", " ");
        Path other = dir.resolve("compact.json");
        Files.writeString(other, compact);
        assertEquals(LearnerFile.readContents(file).tables(), LearnerFile.readContents(other).tables());
    }

    @Test
    void changedValueWithTheOldChecksum_isRefusedAsNotMatching() throws IOException {
        Path file = dir.resolve("model.json");
        LearnerFile.write(everything(), file);
        Map<String, Object> root = JsonEdit.load(file);
        JsonEdit.object(root, "task").put("joints", "7");
        Path bad = dir.resolve("bad.json");
        JsonEdit.saveUnsealed(root, bad);
        InvalidLearnerFileException e = assertThrows(InvalidLearnerFileException.class, () -> LearnerFile.read(bad));
        assertEquals(Reason.CHECKSUM_MISMATCH, e.reason());
        assertTrue(e.getMessage().startsWith(bad + " does not match its checksum: it was changed or damaged after it"
                + " was saved (the file says \"sha256:"), e.getMessage());
    }

    @Test
    void versionTwoWithoutChecksum_isRefused() throws IOException {
        Path file = dir.resolve("model.json");
        LearnerFile.write(everything(), file);
        Map<String, Object> root = JsonEdit.load(file);
        root.remove("checksum");
        Path bad = dir.resolve("bad.json");
        JsonEdit.saveUnsealed(root, bad);
        InvalidLearnerFileException e = assertThrows(InvalidLearnerFileException.class, () -> LearnerFile.read(bad));
        assertEquals(Reason.CORRUPTED, e.reason());
        assertEquals(bad + " is corrupted: field checksum is missing", e.getMessage());
    }

    @Test
    void malformedSections_areRefusedNamingThem() throws IOException {
        Path file = dir.resolve("model.json");
        LearnerFile.write(everything(), file);
        Path bad = dir.resolve("bad.json");
        Map<String, Object> root = JsonEdit.load(file);
        JsonEdit.object(root, "task").put("joints", JsonEdit.number("6"));
        JsonEdit.save(root, bad);
        assertCorrupted(bad, "task.joints must be a string, got the number 6");

        root = JsonEdit.load(file);
        JsonEdit.array(JsonEdit.object(JsonEdit.object(root, "tables"), "training"), "columns").remove(2);
        JsonEdit.save(root, bad);
        assertCorrupted(bad, "tables.training: row 0 has 3 values for 2 columns");

        root = JsonEdit.load(file);
        JsonEdit.object(JsonEdit.object(JsonEdit.object(root, "learners"), "forward"), "config").remove("outputs");
        JsonEdit.save(root, bad);
        assertCorrupted(bad, "field learners.forward.config.outputs is missing");

        root = JsonEdit.load(file);
        root.put("comment", "hello");
        JsonEdit.save(root, bad);
        assertCorrupted(bad, "unknown field comment");
    }

    private static void assertCorrupted(Path file, String ending) {
        InvalidLearnerFileException e = assertThrows(InvalidLearnerFileException.class, () -> LearnerFile.read(file));
        assertEquals(Reason.CORRUPTED, e.reason(), e.getMessage());
        assertTrue(e.getMessage().endsWith(ending), e.getMessage());
    }

    @Test
    void tableAndContents_refuseWhatTheyCannotHold() {
        assertThrows(IllegalArgumentException.class, () -> new LearnerFile.Table(List.of(), new double[0][]));
        IllegalArgumentException twice = assertThrows(IllegalArgumentException.class,
                () -> new LearnerFile.Table(List.of("a", "a"), new double[0][]));
        assertEquals("column \"a\" is named twice in [a, a]", twice.getMessage());
        IllegalArgumentException row = assertThrows(IllegalArgumentException.class,
                () -> new LearnerFile.Table(List.of("a", "b"), new double[][] {{1, 2}, {3}}));
        assertEquals("row 1 has 1 values for 2 columns", row.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new LearnerFile.Table(List.of(""), new double[0][]));
        LearnerState state = new ContextLearner(LearnerConfig.builder().perceptions(1).build()).exportState();
        assertThrows(IllegalArgumentException.class,
                () -> new LearnerFile.Contents(state, Map.of("", "x"), Map.of(), Map.of()));
        assertThrows(IllegalArgumentException.class, () -> new LearnerFile.Contents(null, Map.of(), Map.of(), Map.of()));
        double[][] rows = {{1, 2}};
        LearnerFile.Table t = new LearnerFile.Table(List.of("a", "b"), rows);
        rows[0][0] = 9;
        t.rows()[0][1] = 9;
        assertArrayEquals(new double[] {1, 2}, t.rows()[0], "copied in and out");
        assertThrows(IllegalArgumentException.class, () -> t.column("c"));
    }

    @Test
    void aFileOfAnotherKind_keepsItsSettingsAndNamedLearners_andIsNoLearner() throws IOException {
        ContextLearner forward = twoOutputs(7, 40);
        LearnerFile.Contents composite = new LearnerFile.Contents("composite-2", null, Map.of("task", "planar"),
                Map.of("reach.damping", "3.0", "b", ""), Map.of("forward", forward.exportState()), Map.of());
        Path file = dir.resolve("composite.json");
        LearnerFile.write(composite, file);
        String text = Files.readString(file);
        assertTrue(text.contains("\"kind\" : \"composite-2\"") && !text.contains("\"learner\" :"), text);
        LearnerFile.Contents back = LearnerFile.readContents(file);
        assertEquals("composite-2", back.kind());
        assertEquals(null, back.learner());
        assertEquals(composite.settings(), back.settings());
        assertSameLearner(forward.exportState(), back.learners().get("forward"));
        for (org.junit.jupiter.api.function.Executable read : List.<org.junit.jupiter.api.function.Executable>of(
                () -> LearnerFile.read(file), () -> LearnerFile.read(file, 3), () -> LearnerFile.load(file))) {
            InvalidLearnerFileException e = assertThrows(InvalidLearnerFileException.class, read);
            assertEquals(Reason.WRONG_KIND, e.reason());
            assertEquals(file + " is a learner file of kind \"composite-2\", not a learner (kind \"learner\")",
                    e.getMessage());
        }
    }

    @Test
    void aLearnersFile_hasNoKindField_andItsKindIsLearner() throws IOException {
        Path file = dir.resolve("plain.json");
        LearnerFile.save(twoOutputs(3, 20), file);
        assertTrue(!Files.readString(file).contains("\"kind\"") && !Files.readString(file).contains("\"settings\""));
        assertEquals(LearnerFile.LEARNER, LearnerFile.readContents(file).kind());
        Map<String, Object> root = JsonEdit.load(file);
        root.remove("learner");
        JsonEdit.save(root, file);
        assertCorrupted(file, "field learner is missing");
    }

    @Test
    void kinds_mustBeWords_andALearnersContentsNeedALearner() {
        LearnerState state = twoOutputs(3, 5).exportState();
        for (String bad : new String[] {"", "Reacher", "a b", "-x"}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> new LearnerFile.Contents(bad, state, Map.of(), Map.of(), Map.of(), Map.of()));
            assertTrue(e.getMessage().startsWith("kind must be a word"), e.getMessage());
        }
        assertThrows(IllegalArgumentException.class,
                () -> new LearnerFile.Contents(LearnerFile.LEARNER, null, Map.of(), Map.of(), Map.of(), Map.of()));
        assertThrows(IllegalArgumentException.class,
                () -> new LearnerFile.Contents("x", null, Map.of(), Map.of("", "v"), Map.of(), Map.of()));
    }
}
