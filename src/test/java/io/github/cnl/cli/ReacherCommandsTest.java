package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.reach.ClosedLoop;
import io.github.cnl.reach.ReachResult;
import io.github.cnl.reach.ReachSettings;
import io.github.cnl.reach.Reacher;
import io.github.cnl.reach.ReacherFile;
import io.github.cnl.reach.ReacherModel;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.chain.ChainTask;
import io.github.cnl.tasks.table.CsvTables;
import io.github.cnl.tasks.table.DataTable;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * A saved reacher on the command line: {@code cnl run --exploitation jacobian --save-model},
 * {@code cnl predict} answering by the Jacobian method, and {@code cnl reach} running its closed loop
 * in simulation; each refusal is one line and exit code 2.
 */
class ReacherCommandsTest {

    @TempDir
    Path dir;

    private record Run(int code, String out, String err) {
    }

    private static Run cnl(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        CommandLine cl = CnlCommand.commandLine();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        return new Run(cl.execute(args), out.toString(), err.toString());
    }

    /** A planar reacher saved by run: 3 joints, 200 situations, 5 goals in 2 attempts each. */
    private Path planarModel() {
        Path models = dir.resolve("models");
        Run r = cnl("run", "--exploitation", "jacobian", "--joints", "3", "--train", "200", "--exploit", "5",
                "--attempts", "2", "--episodes", "1", "-q", "--save-model", models.toString());
        assertEquals(0, r.code(), r.err());
        return models.resolve("model-3j-e0.json");
    }

    @Test
    void run_savesTheReacherOfItsEpisode_andPredictAnswersByItsOpenLoop() throws Exception {
        Path model = planarModel();
        ReacherModel saved = ReacherFile.read(model);
        assertEquals(ArmTask.planar(3), saved.task());
        assertEquals(200 + 5 * 2, saved.reacher().situations(), "trained, then every execution of the loop");
        assertEquals(2, saved.reacher().reachSettings().attempts());
        Run r = cnl("predict", "--model", model.toString(), "--goal", "10,20", "--goal", "-5,30");
        assertEquals(0, r.code(), r.err());
        String[] lines = r.out().split("\n");
        assertEquals(2, lines.length, r.out());
        double[] posture = saved.reacher().openLoop().solve(new double[] {10, 20});
        StringBuilder angles = new StringBuilder();
        for (double a : posture) {
            angles.append(angles.length() == 0 ? "" : ", ").append(PredictCommand.number(a, 6));
        }
        assertTrue(lines[0].startsWith("goal (10.0, 20.0): angles [" + angles + "] rad, reached ("), lines[0]);
        Run wrong = cnl("predict", "--model", model.toString(), "--goal", "1,2,3");
        assertEquals(2, wrong.code());
        assertTrue(wrong.err().contains("--goal must be two finite numbers x,y"), wrong.err());
        assertEquals(1, wrong.err().strip().split("\n").length, wrong.err());
        Run table = cnl("predict", "--model", model.toString(), "--data", "q.csv", "--out", "p.csv");
        assertEquals(2, table.code());
        assertTrue(table.err().contains("is a saved reacher of 3 joints (task planar): give --goal"), table.err());
    }

    @Test
    void aSpatialReacherSavedByRun_answersGoalsOfThreeCoordinates() throws Exception {
        Path models = dir.resolve("spatial");
        Run r = cnl("run", "--exploitation", "jacobian", "--task", "spatial", "--joints", "4", "--train", "150",
                "--exploit", "3", "--episodes", "1", "-q", "--save-model", models.toString());
        assertEquals(0, r.code(), r.err());
        Path model = models.resolve("model-4j-spatial-e0.json");
        assertEquals(ArmTask.spatial(4), ReacherFile.read(model).task());
        Run p = cnl("predict", "--model", model.toString(), "--goal", "10,20,5");
        assertEquals(0, p.code(), p.err());
        assertTrue(p.out().startsWith("goal (10.0, 20.0, 5.0): angles ["), p.out());
        Run two = cnl("predict", "--model", model.toString(), "--goal", "10,20");
        assertEquals(2, two.code());
        assertTrue(two.err().contains("--goal must be three finite numbers x,y,z"), two.err());
    }

    @Test
    void reach_runsTheClosedLoopOfTheLoadedReacher_writesEachGoal_andSavesWhatItLearnt() throws Exception {
        Path model = planarModel();
        Path goals = dir.resolve("g.csv");
        Files.writeString(goals, "x,y\n10,20\n-30,5\n20.5,-12\n");
        Path out = dir.resolve("r.csv");
        Path after = dir.resolve("after.json");
        Run r = cnl("reach", "--model", model.toString(), "--goals", goals.toString(), "--attempts", "4", "--out",
                out.toString(), "--save-model", after.toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().startsWith("reached 3 goals of " + goals + " in at most 4 executions each: median error "),
                r.out());

        ReacherModel expected = ReacherFile.read(model);
        ClosedLoop loop = expected.closedLoop(expected.reacher().reachSettings().toBuilder().attempts(4).build());
        DataTable written = CsvTables.read(out);
        assertEquals(List.of("goal_x", "goal_y", "theta1", "theta2", "theta3", "x", "y", "error", "attempts"),
                written.columns());
        double[][] asked = {{10, 20}, {-30, 5}, {20.5, -12}};
        for (int g = 0; g < asked.length; g++) {
            ReachResult result = loop.reach(asked[g]);
            double[] row = written.row(g);
            assertArrayEquals(asked[g], Arrays.copyOfRange(row, 0, 2), 0);
            assertArrayEquals(result.posture(), Arrays.copyOfRange(row, 2, 5), 0);
            assertArrayEquals(result.position(), Arrays.copyOfRange(row, 5, 7), 0);
            double distance = Math.hypot(asked[g][0] - result.position()[0], asked[g][1] - result.position()[1]);
            assertEquals(distance, row[7], 1e-12 * Math.max(1, distance), "the distance from goal to landing");
            assertEquals(result.executions(), row[8], 0);
        }
        Path same = dir.resolve("same.json");
        ReacherFile.write(same, expected);
        assertArrayEquals(Files.readAllBytes(same), Files.readAllBytes(after), "--save-model: the reacher after the goals");
    }

    @Test
    void reach_onARobot_namesItsJoints_andGivesItsSolveRates() throws Exception {
        ChainTask panda = ChainTask.bundled("panda", null);
        Reacher reacher = Reacher.builder(7, 3).limits(panda.limits())
                .reach(ReachSettings.builder().damping(0.1).build()).build();
        VectorSource babble = panda.exploration(new SeededRandom(3));
        for (int i = 0; i < 300; i++) {
            double[] q = babble.next();
            reacher.learn(q, panda.chain().position(q));
        }
        Path model = dir.resolve("panda.json");
        ReacherFile.write(model, new ReacherModel(reacher, panda));
        VectorSource goals = panda.goals(new SeededRandom(4));
        StringBuilder csv = new StringBuilder("x,y,z\n");
        for (int g = 0; g < 4; g++) {
            double[] goal = goals.next();
            csv.append(goal[0]).append(',').append(goal[1]).append(',').append(goal[2]).append('\n');
        }
        Path goalFile = dir.resolve("goals.csv");
        Files.writeString(goalFile, csv);
        Run r = cnl("reach", "--model", model.toString(), "--goals", goalFile.toString(), "--attempts", "3", "--out", "-");
        assertEquals(0, r.code(), r.err());
        List<String> header = new ArrayList<>(List.of("goal_x", "goal_y", "goal_z"));
        header.addAll(panda.chain().jointNames());
        header.addAll(List.of("x", "y", "z", "error", "attempts"));
        assertEquals(String.join(",", header), r.out().split("\n")[0]);
        assertEquals(5, r.out().strip().split("\n").length, r.out());
        assertTrue(r.err().matches("(?s)cnl reach: reached 4 goals of .* in at most 3 executions each: [0-9.]+ % within"
                + " 1 mm, [0-9.]+ % within 5 mm, median error [0-9.]+ m\\s*"), r.err());
        Run p = cnl("predict", "--model", model.toString(), "--goal", "0.3,0.1,0.5");
        assertEquals(0, p.code(), p.err());
        assertTrue(p.out().startsWith("goal (0.3, 0.1, 0.5): joints [") && p.out().contains(" m ("), p.out());
    }

    @Test
    void reach_refusesBadInputsOnOneLine_beforeAnyWork() throws Exception {
        Path model = planarModel();
        Path goals = dir.resolve("g.csv");
        Files.writeString(goals, "x,y\n10,20\n");
        Path out = dir.resolve("r.csv");
        for (String attempts : new String[] {"0", "1001", "-3"}) {
            assertRefused("--attempts must be in [1, 1000], got " + attempts, "reach", "--model", model.toString(),
                    "--goals", goals.toString(), "--attempts", attempts, "--out", out.toString());
        }
        Path bad = dir.resolve("bad.csv");
        Files.writeString(bad, "x,y\n10,20\n3,abc\n");
        Run cell = cnl("reach", "--model", model.toString(), "--goals", bad.toString(), "--attempts", "2", "--out",
                out.toString());
        assertEquals(2, cell.code());
        assertTrue(cell.err().contains("line 3") && cell.err().contains("column"), cell.err());
        Path three = dir.resolve("three.csv");
        Files.writeString(three, "x,y,z\n1,2,3\n");
        assertRefused("--goals " + three + " must have the columns x,y (a goal of the model's task, 2 coordinates),"
                + " got x,y,z", "reach", "--model", model.toString(), "--goals", three.toString(), "--attempts", "2",
                "--out", out.toString());
        Path empty = dir.resolve("empty.csv");
        Files.writeString(empty, "x,y\n");
        assertRefused("has a header but no row of numbers", "reach", "--model", model.toString(), "--goals", empty.toString(),
                "--attempts", "2", "--out", out.toString());
        assertRefused("--out " + model + " is also --model", "reach", "--model", model.toString(), "--goals",
                goals.toString(), "--attempts", "2", "--out", model.toString());
        assertRefused("--save-model " + model + " is also --model", "reach", "--model", model.toString(), "--goals",
                goals.toString(), "--attempts", "2", "--out", out.toString(), "--save-model", model.toString());
        assertRefused("--save-model " + out + " is also --out", "reach", "--model", model.toString(), "--goals",
                goals.toString(), "--attempts", "2", "--out", out.toString(), "--save-model", out.toString());
        assertRefused("does not exist", "reach", "--model", dir.resolve("none.json").toString(), "--goals",
                goals.toString(), "--attempts", "2", "--out", out.toString());
        Path paper = dir.resolve("paper");
        assertEquals(0, cnl("run", "--joints", "2", "--train", "50", "--exploit", "2", "--episodes", "1", "-q",
                "--save-model", paper.toString()).code());
        assertRefused("is a learner file of kind \"learner\", not a saved reacher (kind \"reacher\")", "reach",
                "--model", paper.resolve("model-2j-e0.json").toString(), "--goals", goals.toString(), "--attempts",
                "2", "--out", out.toString());
        Path link = dir.resolve("link.csv");
        Files.createSymbolicLink(link, dir.resolve("target.csv"));
        assertRefused("is a symbolic link", "reach", "--model", model.toString(), "--goals", goals.toString(),
                "--attempts", "2", "--out", link.toString());
        assertFalse(Files.exists(out), "nothing written");
        assertFalse(Files.exists(dir.resolve("target.csv")), "nothing written through the link");
    }

    @Test
    void run_stillRefusesToSaveTheOriginalExploitation() {
        Run r = cnl("run", "--exploitation", "original", "--joints", "2", "--train", "50", "--exploit", "2",
                "--episodes", "1", "-q", "--save-model", dir.resolve("m").toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("not --exploitation original"), r.err());
    }

    private static void assertRefused(String part, String... args) {
        Run r = cnl(args);
        assertEquals(2, r.code(), r.out() + r.err());
        assertTrue(r.err().contains(part), r.err());
        assertEquals(1, r.err().strip().split("\n").length, r.err());
    }
}
