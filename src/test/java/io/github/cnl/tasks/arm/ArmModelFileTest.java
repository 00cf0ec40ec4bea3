package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.persist.InvalidLearnerFileException.Reason;
import io.github.cnl.persist.InvalidLearnerFileException;
import io.github.cnl.persist.LearnerFile;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.Protocol;
import io.github.cnl.tasks.TaskDescription;
import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.arm.GoalSampling;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ArmModelFileTest {

    @TempDir
    Path dir;

    /** A learner of the task trained on 200 postures. */
    static ContextLearner trained(ArmTask task) {
        LearnerConfig config = LearnerConfig.builder().perceptions(task.perceptions()).build();
        return new Episode(config, task, Protocol.builder().learningCycles(200).build(), 21).learn().learner();
    }

    private static final ArmTask PLANAR = ArmTask.planar(2, 10, AngleUnit.RADIAN, GoalSampling.RADIUS);

    @Test
    void writeThenRead_oneFile_givesTheSameLearnerAndTask() throws IOException {
        Path model = dir.resolve("m.json");
        ContextLearner learner = trained(PLANAR);
        ArmModelFile.write(model, new ArmModel(learner, PLANAR));
        try (Stream<Path> files = Files.list(dir)) {
            assertEquals(List.of(model), files.toList(), "one file, no sidecar");
        }
        assertEquals(PLANAR.description().entries(), LearnerFile.readContents(model).task());
        ArmModel back = ArmModelFile.read(model);
        assertEquals(PLANAR, back.task());
        assertEquals(AngleUnit.RADIAN, back.task().unit());
        assertEquals(2, back.joints());
        assertEquals(learner.snapshot(), back.learner().snapshot());
    }

    @Test
    void spatialModel_keepsItsTask() throws IOException {
        ArmTask spatial = ArmTask.spatial(4);
        Path model = dir.resolve("s.json");
        ArmModelFile.write(model, new ArmModel(trained(spatial), spatial));
        ArmModel back = ArmModelFile.read(model);
        assertEquals(spatial, back.task());
        assertEquals(3, back.task().goalLength());
    }

    @Test
    void learnerOfAnotherArm_isRejected() {
        ContextLearner learner = trained(PLANAR);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new ArmModel(learner, ArmTask.planar(3)));
        assertTrue(e.getMessage().startsWith("learner must have 4 perceptions and 1 output"), e.getMessage());
    }

    @Test
    void read_missingFile_namesTheModel() {
        Path model = dir.resolve("missing.json");
        NoSuchFileException e = assertThrows(NoSuchFileException.class, () -> ArmModelFile.read(model));
        assertEquals(model.toString(), e.getFile());
    }

    @Test
    void read_learnerAlone_orAModelOfATable_saysWhatItLacks() throws IOException {
        Path alone = dir.resolve("alone.json");
        LearnerFile.write(trained(PLANAR).exportState(), alone);
        InvalidLearnerFileException e = assertThrows(InvalidLearnerFileException.class, () -> ArmModelFile.read(alone));
        assertEquals(Reason.WRONG_TASK, e.reason());
        assertTrue(e.getMessage().startsWith(alone + " holds a learner but no task description"), e.getMessage());

        Path table = dir.resolve("table.json");
        LearnerFile.write(new LearnerFile.Contents(trained(PLANAR).exportState(),
                TaskDescription.of("task", "table", "inputs", "a,b,c", "outputs", "d").entries(), Map.of(), Map.of()),
                table);
        e = assertThrows(InvalidLearnerFileException.class, () -> ArmModelFile.read(table));
        assertEquals(Reason.WRONG_TASK, e.reason());
        assertEquals(table + " is a model of task \"table\", not of an arm (planar or spatial)", e.getMessage());
    }

    @Test
    void read_malformedDescription_isCorrupted() throws IOException {
        Path model = dir.resolve("m.json");
        LearnerFile.write(new LearnerFile.Contents(trained(PLANAR).exportState(),
                Map.of("task", "planar", "joints", "two"), Map.of(), Map.of()), model);
        InvalidLearnerFileException e = assertThrows(InvalidLearnerFileException.class, () -> ArmModelFile.read(model));
        assertEquals(Reason.CORRUPTED, e.reason());
        assertTrue(e.getMessage().startsWith(model + " has a malformed task description: "), e.getMessage());
    }

    @Test
    void read_armBeyondItsRanges_isCorruptedNamingTheKeyAndTheRange() throws IOException {
        Path model = dir.resolve("m.json");
        Map<String, String> entries = new java.util.TreeMap<>(PLANAR.description().entries());
        entries.put("armLength", "1e308");
        LearnerFile.write(new LearnerFile.Contents(trained(PLANAR).exportState(), entries, Map.of(), Map.of()), model);
        InvalidLearnerFileException e = assertThrows(InvalidLearnerFileException.class, () -> ArmModelFile.read(model));
        assertEquals(Reason.CORRUPTED, e.reason());
        assertTrue(e.getMessage().endsWith("armLength must be in [1.0E-100, 1.0E100], got 1.0E308"), e.getMessage());

        entries.put("armLength", "10");
        entries.put("joints", "2000000000");
        LearnerFile.write(new LearnerFile.Contents(trained(PLANAR).exportState(), entries, Map.of(), Map.of()), model);
        e = assertThrows(InvalidLearnerFileException.class, () -> ArmModelFile.read(model));
        assertEquals(Reason.CORRUPTED, e.reason());
        assertTrue(e.getMessage().contains("joints") && e.getMessage().contains("9999"), e.getMessage());
    }

    @Test
    void aLearnerFileWithASidecarBesideIt_isALearnerAlone() throws IOException {
        Path model = dir.resolve("old.json");
        LearnerFile.write(trained(PLANAR).exportState(), model);
        Files.writeString(model.resolveSibling("old.json.arm.json"), "{\"format\": \"cnl-arm\", \"version\": 1,"
                + " \"joints\": 2, \"armLength\": 10.0, \"angleUnit\": \"RADIAN\"}\n");
        InvalidLearnerFileException e = assertThrows(InvalidLearnerFileException.class, () -> ArmModelFile.read(model));
        assertEquals(Reason.WRONG_TASK, e.reason());
        e = assertThrows(InvalidLearnerFileException.class,
                () -> ArmModelFile.read(model.resolveSibling("old.json.arm.json")));
        assertEquals(Reason.UNSUPPORTED_VERSION, e.reason());
        assertTrue(e.getMessage().contains("never released"), e.getMessage());
    }
}
