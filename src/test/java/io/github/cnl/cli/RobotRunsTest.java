package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** {@code run} and {@code compare} on a robot's chain ({@code --task urdf}): its joints, its limits, its millimetres. */
class RobotRunsTest {

    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int cnl(String... args) {
        CommandLine cli = CnlCommand.commandLine();
        cli.setOut(new PrintWriter(out, true));
        cli.setErr(new PrintWriter(err, true));
        return cli.execute(args);
    }

    private static List<Map<String, String>> rows(Path csv) throws IOException {
        List<String> lines = Files.readAllLines(csv);
        String[] header = lines.get(0).split(",", -1);
        List<Map<String, String>> rows = new ArrayList<>();
        for (String line : lines.subList(1, lines.size())) {
            String[] f = line.split(",", -1);
            Map<String, String> row = new HashMap<>();
            for (int i = 0; i < header.length; i++) {
                row.put(header[i], f[i]);
            }
            rows.add(row);
        }
        return rows;
    }

    @Test
    void compareOnABundledRobot_takesItsJoints_andWritesSolveRatesInMillimetres(@TempDir Path dir) throws IOException {
        Path target = dir.resolve("panda");
        assertEquals(0, cnl("compare", "--task", "urdf", "--urdf", "panda", "--methods",
                "nearest-neighbour,damped-least-squares,closed-loop", "--attempts", "0,3", "--train", "300",
                "--exploit", "40", "--episodes", "1", "--seed", "4", "-q", "--out", target.toString()), err.toString());
        List<Map<String, String>> rows = rows(target.resolve("compare.csv"));
        assertEquals(3, rows.size());
        for (Map<String, String> row : rows) {
            assertEquals("7", row.get("joints"), "the Panda's seven movable joints, without --joints");
            assertEquals("urdf", row.get("task"));
            double solved1 = Double.parseDouble(row.get("solved_1mm"));
            double solved5 = Double.parseDouble(row.get("solved_5mm"));
            assertTrue(solved1 >= 0 && solved1 <= solved5 && solved5 <= 1, row.toString());
            assertTrue(Double.parseDouble(row.get("median_error_m")) <= Double.parseDouble(row.get("p95_error_m")));
            assertTrue(Double.parseDouble(row.get("median_error")) <= Double.parseDouble(row.get("p95_error")));
        }
        Map<String, String> exact = rows.stream().filter(r -> r.get("method").equals("damped-least-squares"))
                .findFirst().orElseThrow();
        assertTrue(Double.parseDouble(exact.get("solved_1mm")) >= 0.9, "the exact model solves its goals: " + exact);
        Map<String, String> nearest = rows.stream().filter(r -> r.get("method").equals("nearest-neighbour"))
                .findFirst().orElseThrow();
        assertEquals(0.0, Double.parseDouble(nearest.get("solved_1mm")), "300 stored postures are centimetres apart");
        assertTrue(Files.readString(target.resolve("plan.txt")).contains("urdf=panda\n"));
    }

    @Test
    void sweepOnABundledRobot_writesItsSolveRates_andThePlanarArmLeavesThemEmpty(@TempDir Path dir) throws IOException {
        Path robot = dir.resolve("robot");
        assertEquals(0, cnl("sweep", "--task", "urdf", "--urdf", "ur5e", "--train", "200", "--exploit", "20", "--seed",
                "2", "--episodes", "1", "-q", "--out", robot.toString()), err.toString());
        Map<String, String> row = rows(robot.resolve("episodes.csv")).get(0);
        assertEquals("6", row.get("joints"));
        assertTrue(Double.parseDouble(row.get("arm_length")) < 2, "the robot's own length, metres: " + row);
        assertTrue(Double.parseDouble(row.get("median_error_m")) > 0, row.toString());
        assertTrue(Double.parseDouble(row.get("solved_5mm")) <= 1, row.toString());
        Path planar = dir.resolve("planar");
        assertEquals(0, cnl("sweep", "--joints", "3", "--train", "100", "--exploit", "20", "--episodes", "1", "-q",
                "--out", planar.toString()), err.toString());
        Map<String, String> arm = rows(planar.resolve("episodes.csv")).get(0);
        assertEquals("", arm.get("solved_1mm"), "an arm in length units has no millimetres");
        assertTrue(Double.parseDouble(arm.get("p95_error")) >= Double.parseDouble(arm.get("median_error")));
    }

    @Test
    void wrongJoints_otherTask_missingRobot_orUnreadableFile_exitTwoNamingTheOption(@TempDir Path dir) {
        assertEquals(2, cnl("compare", "--task", "urdf", "--urdf", "panda", "--joints", "3", "--out",
                dir.resolve("a").toString()));
        assertTrue(err.toString().contains("--joints must be 7 with --urdf panda"), err.toString());
        assertEquals(2, cnl("run", "--task", "spatial", "--joints", "4", "--urdf", "panda"));
        assertTrue(err.toString().contains("--urdf and --tip are for --task urdf"), err.toString());
        assertEquals(2, cnl("run", "--task", "urdf"));
        assertTrue(err.toString().contains("--task urdf needs --urdf NAME|PATH"), err.toString());
        assertEquals(2, cnl("run", "--task", "urdf", "--urdf", "iiwa14", "--arm-length", "2"));
        assertTrue(err.toString().contains("--arm-length is for the arms of equal segments"), err.toString());
        assertEquals(2, cnl("compare", "--task", "urdf", "--urdf", dir.resolve("none.urdf").toString(), "--out",
                dir.resolve("d").toString()));
        assertTrue(err.toString().contains("--urdf " + dir.resolve("none.urdf") + " does not exist"), err.toString());
        assertTrue(Files.notExists(dir.resolve("a")) && Files.notExists(dir.resolve("d")), "nothing written");
    }

    @Test
    void aRobotsJacobians_comeFromItsChainsStructureByDefault_otherSourcesByOption_andChainIsRefusedOnThePlane(
            @TempDir Path dir) throws IOException {
        Path target = dir.resolve("chain");
        assertEquals(0, cnl("compare", "--task", "urdf", "--urdf", "ur5e", "--methods", "closed-loop", "--attempts", "3",
                "--train", "300", "--exploit", "20", "--episodes", "1", "-q", "--out", target.toString()),
                err.toString());
        Map<String, String> row = rows(target.resolve("compare.csv")).get(0);
        assertEquals("", row.get("neighborhood"), "no forward model, no k_N: " + row);
        assertTrue(Files.readString(target.resolve("plan.txt")).contains("jacobians=chain\n"));
        Path contexts = dir.resolve("contexts");
        assertEquals(0, cnl("compare", "--task", "urdf", "--urdf", "ur5e", "--methods", "jacobian", "--train", "300",
                "--exploit", "5", "--episodes", "1", "--jacobians", "contexts", "-q", "--out", contexts.toString()),
                err.toString());
        assertTrue(Files.readString(contexts.resolve("plan.txt")).contains("jacobians=contexts\n"));
        assertEquals(2, cnl("compare", "--jacobians", "chain", "--out", dir.resolve("plane").toString()));
        assertTrue(err.toString().contains("--jacobians chain fits a chain's structure in 3 task coordinates"),
                err.toString());
        assertEquals(2, cnl("compare", "--jacobians", "kernel", "--out", dir.resolve("bad").toString()));
        assertTrue(err.toString().contains("--jacobians must be contexts, samples or chain, got 'kernel'"),
                err.toString());
        assertTrue(Files.notExists(dir.resolve("plane")) && Files.notExists(dir.resolve("bad")));
    }
}
