package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.SeedPlan;
import io.github.cnl.studies.ArmAxes;
import io.github.cnl.studies.ArmStudies;
import io.github.cnl.studies.EpisodeParameters;
import io.github.cnl.studies.LearningEpisode;
import io.github.cnl.tasks.arm.ArmModelFile;
import io.github.cnl.tasks.arm.ArmTask;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** {@code cnl run --save-model DIR}, then {@code cnl predict} from a saved model. */
class RunSaveModelTest {

    private static int execute(StringWriter out, StringWriter err, String... args) {
        CommandLine cl = CnlCommand.commandLine();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        return cl.execute(args);
    }

    @Test
    void run_saveModel_writesOneModelPerEpisodeThatPredictAnswersFrom(@TempDir Path dir) throws Exception {
        Path models = dir.resolve("models");
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = execute(out, err, "run", "--joints", "2", "--train", "150", "--exploit", "10", "--episodes", "2",
                "--threads", "1", "-q", "--save-model", models.toString());
        assertEquals(0, code, err.toString());
        for (int e = 0; e < 2; e++) {
            Path model = models.resolve("model-2j-e" + e + ".json");
            assertTrue(Files.isRegularFile(model), model + " written");
            assertFalse(Files.exists(model.resolveSibling(model.getFileName() + ".arm.json")), "one file, no sidecar");
        }
        var saved = ArmModelFile.read(models.resolve("model-2j-e0.json"));
        assertEquals(ArmTask.planar(2), saved.task());
        assertEquals(3, saved.learner().perceptions());

        StringWriter predicted = new StringWriter();
        code = execute(predicted, err, "predict", "--model", models.resolve("model-2j-e0.json").toString(),
                "--goal", "10,20");
        assertEquals(0, code, err.toString());
        assertTrue(predicted.toString().startsWith("goal (10.0, 20.0): angles ["), predicted.toString());
    }

    @Test
    void run_saveModel_savesExactlyTheLearnerOfTheEpisode(@TempDir Path dir) throws Exception {
        Path models = dir.resolve("m");
        int code = execute(new StringWriter(), new StringWriter(), "run", "--joints", "3", "--train", "120",
                "--exploit", "5", "--episodes", "1", "-q", "--save-model", models.toString());
        assertEquals(0, code);
        Cell cell = ArmStudies.sweepGrid().value(ArmAxes.TRAIN, 120).value(ArmAxes.EXPLOIT, 5).build().cells().get(0);
        EpisodeParameters p = ArmStudies.parameters(cell, new SeedPlan(0, 1).seed(cell, 0));
        var saved = ArmModelFile.read(models.resolve("model-3j-e0.json"));
        assertEquals(LearningEpisode.runDetailed(p).learner().snapshot(), saved.learner().snapshot());
    }

    @Test
    void run_saveModel_spatial_savesTheSpatialTask_andPredictTakesThreeCoordinates(@TempDir Path dir) throws Exception {
        Path models = dir.resolve("s");
        StringWriter err = new StringWriter();
        int code = execute(new StringWriter(), err, "run", "--task", "spatial", "--joints", "4", "--train", "150",
                "--exploit", "5", "--episodes", "1", "-q", "--save-model", models.toString());
        assertEquals(0, code, err.toString());
        var saved = ArmModelFile.read(models.resolve("model-4j-spatial-e0.json"));
        assertEquals(ArmTask.spatial(4), saved.task());
        StringWriter predicted = new StringWriter();
        code = execute(predicted, err, "predict", "--model", models.resolve("model-4j-spatial-e0.json").toString(),
                "--goal", "10,20,5");
        assertEquals(0, code, err.toString());
        assertTrue(predicted.toString().startsWith("goal (10.0, 20.0, 5.0): angles ["), predicted.toString());
    }

    @Test
    void run_saveModelIntoAFile_isAUsageErrorAndRunsNothing(@TempDir Path dir) throws Exception {
        Path file = Files.writeString(dir.resolve("taken"), "x");
        StringWriter err = new StringWriter();
        int code = execute(new StringWriter(), err, "run", "--joints", "2", "--train", "50", "--episodes", "1",
                "--save-model", file.toString());
        assertEquals(2, code);
        assertTrue(err.toString().contains("--save-model"), err.toString());
        assertEquals(1, err.toString().strip().lines().count(), err.toString());
    }

    @Test
    void run_saveModel_ofARobotsPaperLearner_isAUsageErrorBeforeAnyEpisode(@TempDir Path dir) {
        StringWriter err = new StringWriter();
        Path models = dir.resolve("models");
        int code = execute(new StringWriter(), err, "run", "--task", "urdf", "--urdf", "ur5e", "--train", "50",
                "--exploit", "5", "--episodes", "1", "--save-model", models.toString());
        assertEquals(2, code, err.toString());
        assertTrue(err.toString().contains("--save-model with --task urdf saves the reacher of --exploitation"
                + " jacobian"), err.toString());
        assertFalse(Files.exists(models));
    }
}
