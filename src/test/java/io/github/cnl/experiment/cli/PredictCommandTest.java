package io.github.cnl.experiment.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.tasks.arm.Exploration;
import io.github.cnl.tasks.arm.InverseKinematicsTask;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.persist.ArmModelFile;
import io.github.cnl.persist.LearnerFile;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

class PredictCommandTest {

    private static final double LENGTH = 50;
    private static final Pattern LINE = Pattern.compile("goal \\((\\S+), (\\S+)\\): angles \\[(\\S+), (\\S+)\\] rad,"
            + " reached \\((\\S+), (\\S+)\\), error (\\S+) \\((\\S+)% of the reachable diameter\\)(.*)");

    @TempDir
    static Path dir;

    private static Path model;

    /** A 2-joint arm of length 50 learnt from 300 postures, saved with its sidecar. */
    @BeforeAll
    static void learnAndSave() throws IOException {
        InverseKinematicsTask task = new InverseKinematicsTask(PlanarArm.equalSegments(2, LENGTH));
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(task.perceptions()).seed(8)
                .build());
        Exploration exploration = new Exploration(2, new SeededRandom(9));
        for (int k = 0; k < 300; k++) {
            double[] posture = exploration.nextPosture();
            learner.learn(task.perceptions(posture), task.oracle(posture));
        }
        model = dir.resolve("arm2.json");
        ArmModelFile.write(model, learner, 2, LENGTH);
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
        var loaded = ArmModelFile.read(model);
        for (int g = 0; g < 2; g++) {
            Matcher m = LINE.matcher(lines[g]);
            assertTrue(m.matches(), lines[g]);
            assertEquals(goals[g][0], Double.parseDouble(m.group(1)));
            assertEquals(goals[g][1], Double.parseDouble(m.group(2)));
            double t1 = Double.parseDouble(m.group(3));
            double t2 = Double.parseDouble(m.group(4));
            double[] expected = loaded.task().posture(loaded.learner().exploit(new int[] {0, 1}, goals[g]));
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
    }

    @Test
    void predict_missingModel_failsWithOneLine() {
        Path none = dir.resolve("none.json");
        Run r = run("--model", none.toString(), "--goal", "1,2");
        assertEquals(1, r.code());
        assertEquals("predict: " + ArmModelFile.sidecar(none) + " does not exist\n", r.err());
    }

    @Test
    void predict_corruptModel_failsWithTheLearnerFileMessage() throws IOException {
        Path bad = dir.resolve("bad.json");
        Files.copy(ArmModelFile.sidecar(model), ArmModelFile.sidecar(bad));
        String text = Files.readString(model);
        Files.writeString(bad, text.substring(0, text.length() / 3));
        Run r = run("--model", bad.toString(), "--goal", "1,2");
        assertEquals(1, r.code());
        assertTrue(r.err().startsWith("predict: " + bad + " is truncated or not valid JSON at line "), r.err());
        assertEquals(1, r.err().lines().count(), r.err());
        assertEquals("", r.out());
    }

    @Test
    void predict_modelThatLearntNothing_failsWithOneLine() throws IOException {
        Path empty = dir.resolve("empty.json");
        LearnerFile.write(new ContextLearner(LearnerConfig.builder().perceptions(3).build()).exportState(), empty);
        Files.copy(ArmModelFile.sidecar(model), ArmModelFile.sidecar(empty));
        Run r = run("--model", empty.toString(), "--goal", "1,2");
        assertEquals(1, r.code());
        assertEquals("predict: " + empty + " holds a learner that has learnt nothing yet\n", r.err());
    }
}
