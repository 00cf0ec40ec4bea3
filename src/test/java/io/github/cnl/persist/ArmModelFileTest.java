package io.github.cnl.persist;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.Exploration;
import io.github.cnl.tasks.arm.InverseKinematicsTask;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.persist.InvalidLearnerFileException.Reason;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ArmModelFileTest {

    @TempDir
    Path dir;

    /** A learner of a 2-joint arm of length 10 trained on 200 postures. */
    static ContextLearner trained(AngleUnit unit) {
        InverseKinematicsTask task = new InverseKinematicsTask(PlanarArm.equalSegments(2, 10), unit);
        ContextLearner learner = new ContextLearner(
                LearnerConfig.builder().perceptions(task.perceptions()).seed(21).build());
        Exploration exploration = new Exploration(2, new SeededRandom(22));
        for (int k = 0; k < 200; k++) {
            double[] posture = exploration.nextPosture();
            learner.learn(task.perceptions(posture), task.oracle(posture));
        }
        return learner;
    }

    @Test
    void sidecar_isTheModelNamePlusArmJson() {
        assertEquals(Path.of("out", "m.json.arm.json"), ArmModelFile.sidecar(Path.of("out", "m.json")));
    }

    @Test
    void writeThenRead_givesTheSameLearnerAndArm() throws IOException {
        ContextLearner learner = trained(AngleUnit.CENTIRADIAN);
        Path model = dir.resolve("arm.json");
        ArmModelFile.write(model, learner, 2, 10);
        String sidecar = Files.readString(ArmModelFile.sidecar(model));
        assertTrue(sidecar.contains("\"format\" : \"cnl-arm\"") && sidecar.contains("\"joints\" : 2")
                && sidecar.contains("\"armLength\" : 10.0") && sidecar.contains("\"angleUnit\" : \"CENTIRADIAN\""),
                sidecar);
        ArmModel back = ArmModelFile.read(model);
        assertEquals(2, back.joints());
        assertEquals(10.0, back.armLength());
        assertEquals(AngleUnit.CENTIRADIAN, back.angleUnit());
        assertEquals(learner.snapshot(), back.learner().snapshot());
        assertEquals(10.0, back.arm().totalLength());
        assertEquals(3, back.task().perceptions());
        try (var files = Files.list(dir)) {
            assertEquals(List.of(model, ArmModelFile.sidecar(model)), files.sorted().toList());
        }
    }

    @Test
    void writeThenRead_radianModel_keepsTheUnit() throws IOException {
        Path model = dir.resolve("rad.json");
        ArmModelFile.write(model, new ArmModel(trained(AngleUnit.RADIAN), 2, 10, AngleUnit.RADIAN));
        assertEquals(AngleUnit.RADIAN, ArmModelFile.read(model).angleUnit());
    }

    @Test
    void write_learnerOfAnotherArm_isRejectedAndWritesNothing() throws IOException {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ArmModelFile.write(dir.resolve("m.json"), trained(AngleUnit.CENTIRADIAN), 3, 10));
        assertEquals("learner must have joints + 1 = 4 perceptions for an arm of 3 joints, got 3", e.getMessage());
        try (var files = Files.list(dir)) {
            assertEquals(0, files.count());
        }
    }

    @Test
    void write_badArm_isRejected() {
        ContextLearner learner = trained(AngleUnit.CENTIRADIAN);
        assertThrows(IllegalArgumentException.class, () -> ArmModelFile.write(dir.resolve("m.json"), learner, 2, 0));
        assertThrows(IllegalArgumentException.class, () -> ArmModelFile.write(dir.resolve("m.json"), learner, 1, 10));
    }

    @Test
    void read_withoutSidecar_throwsNoSuchFileNamingTheSidecar() throws IOException {
        Path model = dir.resolve("m.json");
        LearnerFile.write(trained(AngleUnit.CENTIRADIAN).exportState(), model);
        NoSuchFileException e = assertThrows(NoSuchFileException.class, () -> ArmModelFile.read(model));
        assertEquals(ArmModelFile.sidecar(model).toString(), e.getFile());
    }

    @Test
    void read_sidecarOfAnotherArm_refusesTheLearnerNamingBothCounts() throws IOException {
        Path model = dir.resolve("m.json");
        ArmModelFile.write(model, trained(AngleUnit.CENTIRADIAN), 2, 10);
        Path sidecar = ArmModelFile.sidecar(model);
        Files.writeString(sidecar, Files.readString(sidecar).replace("\"joints\" : 2", "\"joints\" : 5"));
        InvalidLearnerFileException e = assertThrows(InvalidLearnerFileException.class, () -> ArmModelFile.read(model));
        assertEquals(Reason.WRONG_PERCEPTIONS, e.reason());
        assertEquals(model + " holds a learner of 3 perceptions; expected 6", e.getMessage());
    }

    @Test
    void read_badSidecar_isRefusedNamingTheSidecar() throws IOException {
        Path model = dir.resolve("m.json");
        ArmModelFile.write(model, trained(AngleUnit.CENTIRADIAN), 2, 10);
        Path sidecar = ArmModelFile.sidecar(model);
        String good = Files.readString(sidecar);

        Files.writeString(sidecar, good.replace("CENTIRADIAN", "DEGREE"));
        InvalidLearnerFileException e = assertThrows(InvalidLearnerFileException.class, () -> ArmModelFile.read(model));
        assertEquals(sidecar + " is corrupted: angleUnit must be one of [RADIAN, CENTIRADIAN], got \"DEGREE\"",
                e.getMessage());

        Files.writeString(sidecar, good.replace("\"armLength\" : 10.0", "\"armLength\" : -1"));
        e = assertThrows(InvalidLearnerFileException.class, () -> ArmModelFile.read(model));
        assertEquals(sidecar + " is corrupted: armLength must be finite and > 0, got -1.0", e.getMessage());

        Files.writeString(sidecar, good.replace("\"version\" : 1", "\"version\" : 7"));
        e = assertThrows(InvalidLearnerFileException.class, () -> ArmModelFile.read(model));
        assertEquals(Reason.UNSUPPORTED_VERSION, e.reason());

        Files.writeString(sidecar, good.replace("cnl-arm", "cnl-learner"));
        e = assertThrows(InvalidLearnerFileException.class, () -> ArmModelFile.read(model));
        assertEquals(Reason.NOT_A_CNL_FILE, e.reason());
        assertFalse(e.getMessage().contains("\n"));
    }
}
