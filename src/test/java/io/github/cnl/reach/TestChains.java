package io.github.cnl.reach;

import io.github.cnl.tasks.chain.ChainTask;
import java.util.List;
import java.util.Locale;

/**
 * Robots of the tests' own, unlike the bundled ones, to check that reaching does not depend on the
 * bundled robots' geometry: {@code snake6} (6 revolute joints, axes alternating z, y, x, links
 * shrinking from 0.35 m to 0.08 m, asymmetric limits), {@code offset7} (7 revolute joints with
 * lateral offsets, tilted frames, axes along x, y and z and limits of ±1.2 to ±3 rad) and
 * {@code slider5} (5 joints, the third one prismatic).
 */
public final class TestChains {

    /** The names {@link #task} knows. */
    public static final List<String> NAMES = List.of("snake6", "offset7", "slider5");

    private TestChains() {
    }

    /**
     * {@return the task of one of {@link #NAMES}}
     *
     * @param name the robot's name
     * @throws IllegalArgumentException if the name is not one of {@link #NAMES}
     */
    public static ChainTask task(String name) {
        return ChainTask.fromUrdf(urdf(name), null);
    }

    /**
     * {@return the URDF text of one of {@link #NAMES}}
     *
     * @param name the robot's name
     */
    public static String urdf(String name) {
        switch (name) {
            case "snake6":
                return chain(name, new String[][] {
                    // xyz, rpy, axis, lower, upper, type
                    {"0 0 0.2", "0 0 0", "0 0 1", "-2.8", "2.6", "revolute"},
                    {"0 0 0.05", "0 0 0", "0 1 0", "-1.9", "1.7", "revolute"},
                    {"0 0 0.35", "0 0 0", "1 0 0", "-2.2", "2.4", "revolute"},
                    {"0 0 0.28", "0 0 0", "0 1 0", "-2.5", "2.0", "revolute"},
                    {"0 0 0.2", "0 0 0", "0 0 1", "-3.0", "3.0", "revolute"},
                    {"0 0 0.14", "0 0 0", "0 1 0", "-1.6", "1.8", "revolute"},
                }, "0 0 0.08");
            case "offset7":
                return chain(name, new String[][] {
                    {"0 0 0.3", "0 0 0", "0 0 1", "-3.0", "3.0", "revolute"},
                    {"0.05 0 0.1", "0.3 0 0", "0 1 0", "-1.5", "2.0", "revolute"},
                    {"0 0.04 0.3", "0 0 0.4", "1 0 0", "-2.5", "2.5", "revolute"},
                    {"0.03 0 0.25", "0 -0.2 0", "0 1 0", "-2.2", "1.2", "revolute"},
                    {"0 -0.03 0.2", "0.1 0.1 0", "0 0 1", "-2.8", "2.8", "revolute"},
                    {"0.02 0 0.15", "0 0 0", "0 1 0", "-1.8", "1.8", "revolute"},
                    {"0 0 0.1", "0 0.2 0", "1 0 0", "-2.9", "2.9", "revolute"},
                }, "0.05 0 0.06");
            case "slider5":
                return chain(name, new String[][] {
                    {"0 0 0.1", "0 0 0", "0 0 1", "-2.9", "2.9", "revolute"},
                    {"0 0 0.2", "0 0 0", "0 1 0", "-1.4", "1.6", "revolute"},
                    {"0 0 0.3", "0 0 0", "0 0 1", "0.0", "0.3", "prismatic"},
                    {"0 0 0.1", "0 0 0", "0 1 0", "-2.3", "2.3", "revolute"},
                    {"0 0 0.25", "0 0 0", "1 0 0", "-2.0", "2.0", "revolute"},
                }, "0 0 0.12");
            default:
                throw new IllegalArgumentException("robot must be one of " + NAMES + ", got " + name);
        }
    }

    private static String chain(String name, String[][] joints, String tip) {
        StringBuilder s = new StringBuilder();
        s.append("<robot name=\"").append(name).append("\">\n");
        for (int i = 0; i <= joints.length + 1; i++) {
            s.append("  <link name=\"l").append(i).append("\"/>\n");
        }
        for (int i = 0; i < joints.length; i++) {
            String[] j = joints[i];
            s.append(String.format(Locale.ROOT, "  <joint name=\"j%d\" type=\"%s\"><parent link=\"l%d\"/>"
                    + "<child link=\"l%d\"/><origin xyz=\"%s\" rpy=\"%s\"/><axis xyz=\"%s\"/>"
                    + "<limit lower=\"%s\" upper=\"%s\" effort=\"1\" velocity=\"1\"/></joint>%n",
                    i + 1, j[5], i, i + 1, j[0], j[1], j[2], j[3], j[4]));
        }
        s.append(String.format(Locale.ROOT, "  <joint name=\"tip\" type=\"fixed\"><parent link=\"l%d\"/>"
                + "<child link=\"l%d\"/><origin xyz=\"%s\" rpy=\"0 0 0\"/></joint>%n", joints.length,
                joints.length + 1, tip));
        s.append("</robot>\n");
        return s.toString();
    }
}
