package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.persist.LearnerFile;
import io.github.cnl.tasks.Answer;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.Protocol;
import io.github.cnl.tasks.TaskLearner;
import io.github.cnl.tasks.arm.ArmModel;
import io.github.cnl.tasks.arm.ArmModelFile;
import io.github.cnl.tasks.arm.ArmTask;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** {@code cnl predict} from arm models; the table models are in {@link LearnCommandTest}. */
class PredictCommandTest {

    private static final double LENGTH = 50;
    private static final Pattern LINE = Pattern.compile("goal \\((\\S+), (\\S+)\\): angles \\[(\\S+), (\\S+)\\] rad,"
            + " reached \\((\\S+), (\\S+)\\), error (\\S+) \\((\\S+)% of the reachable diameter\\)(.*)");

    @TempDir
    static Path dir;

    private static Path model;
    private static Path spatialModel;

    private static ContextLearner trained(ArmTask task, int cycles) {
        LearnerConfig config = LearnerConfig.builder().perceptions(task.perceptions()).build();
        return new Episode(config, task, Protocol.builder().learningCycles(cycles).build(), 9).learn().learner();
    }

    /** A 2-joint planar arm of length 50 and a 4-joint spatial arm, each saved as one file. */
    @BeforeAll
    static void learnAndSave() throws IOException {
        ArmTask planar = ArmTask.planar(2);
        model = dir.resolve("arm2.json");
        ArmModelFile.write(model, new ArmModel(trained(planar, 300), planar));
        ArmTask spatial = ArmTask.spatial(4);
        spatialModel = dir.resolve("spatial4.json");
        ArmModelFile.write(spatialModel, new ArmModel(trained(spatial, 300), spatial));
    }

    private record Run(int code, String out, String err) {
    }

    private static Run run(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        CommandLine cl = new CommandLine(new PredictCommand());
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int code = cl.execute(args);
        return new Run(code, out.toString(), err.toString());
    }

    @Test
    void predict_twoGoals_printsAnglesReachedPointAndErrorOfEach() throws IOException {
        Run r = run("--model", model.toString(), "--goal", "20,10", "--goal=-30.5,-12");
        assertEquals(0, r.code(), r.err());
        assertEquals("", r.err());
        String[] lines = r.out().split("\n");
        assertEquals(2, lines.length, r.out());
        double[][] goals = {{20, 10}, {-30.5, -12}};
        ArmModel loaded = ArmModelFile.read(model);
        for (int g = 0; g < 2; g++) {
            Matcher m = LINE.matcher(lines[g]);
            assertTrue(m.matches(), lines[g]);
            assertEquals(goals[g][0], Double.parseDouble(m.group(1)));
            assertEquals(goals[g][1], Double.parseDouble(m.group(2)));
            double t1 = Double.parseDouble(m.group(3));
            double t2 = Double.parseDouble(m.group(4));
            Answer a = TaskLearner.of(loaded.learner()).answer(loaded.task().query(goals[g]));
            double[] expected = loaded.task().posture(a);
            assertEquals(expected[0], t1, 1e-6);
            assertEquals(expected[1], t2, 1e-6);
            double x = LENGTH / 2 * (Math.cos(t1) + Math.cos(t1 + t2));
            double y = LENGTH / 2 * (Math.sin(t1) + Math.sin(t1 + t2));
            double rx = Double.parseDouble(m.group(5));
            double ry = Double.parseDouble(m.group(6));
            assertEquals(x, rx, 1e-4);
            assertEquals(y, ry, 1e-4);
            double error = Double.parseDouble(m.group(7));
            assertEquals(Math.hypot(goals[g][0] - rx, goals[g][1] - ry), error, 1e-5);
            assertEquals(100 * error / (2 * LENGTH), Double.parseDouble(m.group(8)), 1e-4);
            assertEquals("", m.group(9));
        }
    }

    @Test
    void predict_aGoalFarOutsideTheReach_printsReadableNumbers_andSaysItIsOutside() {
        Run r = run("--model", model.toString(), "--goal", "1e99,0");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("goal outside the reachable zone"), r.out());
        assertTrue(r.out().length() < 300, "no number is written out in hundreds of digits: " + r.out());
        assertTrue(r.out().contains("e+"), r.out());
    }

    @Test
    void number_isFixedBelowAMillion_andScientificFromThereOn() {
        assertEquals("12.345600", PredictCommand.number(12.3456, 6));
        assertEquals("-999999.5000", PredictCommand.number(-999999.5, 4));
        assertEquals("1.0000e+99", PredictCommand.number(1e99, 4));
    }

    @Test
    void predict_spatialModel_takesThreeCoordinates() {
        Run r = run("--model", spatialModel.toString(), "--goal", "10,5,-3");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().startsWith("goal (10.0, 5.0, -3.0): angles ["), r.out());
        assertTrue(r.out().contains("] rad, reached ("), r.out());
        Run two = run("--model", spatialModel.toString(), "--goal", "10,5");
        assertEquals(2, two.code());
        assertEquals("--goal must be three finite numbers x,y,z (e.g. --goal 20,-5.5,10), got '10,5'",
                two.err().lines().findFirst().orElse(""));
    }

    @Test
    void predict_task_mustMatchTheModelsTask() {
        Run same = run("--model", spatialModel.toString(), "--task", "spatial", "--goal", "10,5,-3");
        assertEquals(0, same.code(), same.err());
        Run other = run("--model", spatialModel.toString(), "--task", "planar", "--goal", "10,5");
        assertEquals(2, other.code());
        assertEquals("predict: --task planar was given, but " + spatialModel + " is a model of task \"spatial\"\n",
                other.err());
        assertEquals("", other.out());
    }

    @Test
    void predict_goalOutOfReach_saysSo() {
        Run r = run("--model", model.toString(), "--goal", "80,0");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().strip().endsWith(", goal outside the reachable zone"), r.out());
    }

    @Test
    void predict_malformedGoal_isAUsageErrorOnOneLine() {
        for (String goal : new String[] {"1,abc", "1", "1,2,3", "NaN,2", ","}) {
            Run r = run("--model", model.toString(), "--goal", goal);
            assertEquals(2, r.code(), goal);
            assertEquals("--goal must be two finite numbers x,y (e.g. --goal 20,-5.5), got '" + goal + "'",
                    r.err().lines().findFirst().orElse(""));
            assertEquals("", r.out());
        }
    }

    @Test
    void predict_missingOptions_areUsageErrors() {
        assertEquals(2, run("--model", model.toString()).code());
        assertEquals(2, run("--goal", "1,2").code());
        assertEquals(2, run("--model", model.toString(), "--goal", "1,2", "--frobnicate").code());
        Run r = run("--model", model.toString(), "--goal", "1,2", "--data", "q.csv");
        assertEquals(2, r.code());
        assertEquals("predict: " + model + " is a model of a planar arm of 2 joints: give --goal, not --data or --out\n",
                r.err());
    }

    @Test
    void predict_missingModel_namesTheModelFile() {
        Path none = dir.resolve("missing.json");
        Run r = run("--model", none.toString(), "--goal", "1,2");
        assertEquals(2, r.code());
        assertEquals("predict: model file " + none + " does not exist\n", r.err());
    }

    @Test
    void predict_anArmSidecarAsModel_isRefusedAsNeverReleased() throws IOException {
        Path sidecar = dir.resolve("old.json.arm.json");
        Files.writeString(sidecar, "{\"format\": \"cnl-arm\", \"version\": 1, \"joints\": 2, \"armLength\": 50.0,"
                + " \"angleUnit\": \"CENTIRADIAN\"}\n");
        Run r = run("--model", sidecar.toString(), "--goal", "1,2");
        assertEquals(2, r.code());
        assertTrue(r.err().contains("is an arm sidecar (format \"cnl-arm\"), a format of cnl's development that was"
                + " never released"), r.err());
        assertEquals(1, r.err().lines().count(), r.err());
    }

    @Test
    void predict_learnerAlone_saysWhatItLacks() throws IOException {
        Path alone = dir.resolve("alone.json");
        LearnerFile.write(ArmModelFile.read(model).learner().exportState(), alone);
        Run r = run("--model", alone.toString(), "--goal", "1,2");
        assertEquals(2, r.code());
        assertTrue(r.err().startsWith("predict: " + alone + " holds a learner alone, without the description of its"
                + " task"), r.err());
        assertEquals(1, r.err().lines().count(), r.err());
    }

    @Test
    void predict_corruptModel_isRefusedWithTheLearnerFileMessage() throws IOException {
        Path bad = dir.resolve("bad.json");
        String text = Files.readString(model);
        Files.writeString(bad, text.substring(0, text.length() / 3));
        Run r = run("--model", bad.toString(), "--goal", "1,2");
        assertEquals(2, r.code());
        assertTrue(r.err().startsWith("predict: " + bad + " is truncated or not valid JSON at line "), r.err());
        assertEquals(1, r.err().lines().count(), r.err());
        assertEquals("", r.out());
    }

    @Test
    void predict_modelThatLearntNothing_isRefusedWithOneLine() throws IOException {
        Path empty = dir.resolve("empty.json");
        LearnerFile.write(new LearnerFile.Contents(new ContextLearner(LearnerConfig.builder().perceptions(3).build())
                .exportState(), ArmTask.planar(2).description().entries(), Map.of(), Map.of()), empty);
        Run r = run("--model", empty.toString(), "--goal", "1,2");
        assertEquals(2, r.code());
        assertEquals("predict: " + empty + " holds a learner that has learnt nothing yet\n", r.err());
    }
}
