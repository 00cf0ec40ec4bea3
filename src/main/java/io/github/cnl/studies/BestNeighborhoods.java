package io.github.cnl.studies;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Map;
import java.util.SortedMap;
import java.util.TreeMap;

/**
 * The best neighbourhood multiplier k_N of each arm, for the comparison's learner with cooperation:
 * written {@code 2=4.0,3=6.0} (joints=k_N, sorted by joints); an arm not listed gets
 * {@value #OTHERWISE}.
 *
 * @param byJoints k_N by number of joints (an unmodifiable sorted copy)
 */
public record BestNeighborhoods(SortedMap<Integer, Double> byJoints) {

    /** The k_N of an arm not listed. */
    public static final double OTHERWISE = 8;

    /** No arm listed: k_N {@value #OTHERWISE} for all. */
    public static final BestNeighborhoods NONE = new BestNeighborhoods(new TreeMap<>());

    /**
     * Checks and copies.
     *
     * @param byJoints k_N by number of joints: joints &ge; 2, each k_N finite and &ge; 0
     * @throws IllegalArgumentException naming the arm whose value is out of range
     */
    public BestNeighborhoods {
        TreeMap<Integer, Double> copy = new TreeMap<>();
        for (Map.Entry<Integer, Double> e : byJoints.entrySet()) {
            if (e.getKey() == null || e.getKey() < 2) {
                throw new IllegalArgumentException("best_neighborhood: joints must be >= 2, got " + e.getKey());
            }
            double kN = e.getValue() == null ? Double.NaN : e.getValue();
            if (!(kN >= 0) || !Double.isFinite(kN)) {
                throw new IllegalArgumentException("best_neighborhood: k_N of " + e.getKey()
                        + " joints must be finite and >= 0, got " + kN);
            }
            copy.put(e.getKey(), kN + 0.0);
        }
        byJoints = Collections.unmodifiableSortedMap(copy);
    }

    /**
     * {@return its k_N}
     *
     * @param joints an arm's number of joints
     */
    public double of(int joints) {
        return byJoints.getOrDefault(joints, OTHERWISE);
    }

    /**
     * Reads {@code N=KN,N=KN,...}; an empty text is {@link #NONE}.
     *
     * @param text the text
     * @return the map
     * @throws IllegalArgumentException if an item is not two numbers N=KN, an arm repeats or a value
     *         is out of range
     */
    public static BestNeighborhoods parse(String text) {
        TreeMap<Integer, Double> map = new TreeMap<>();
        if (text.isBlank()) {
            return NONE;
        }
        for (String item : text.split(",", -1)) {
            String[] kv = item.trim().split("=", -1);
            try {
                if (kv.length != 2) {
                    throw new NumberFormatException();
                }
                int joints = Integer.parseInt(kv[0].trim());
                if (map.put(joints, Double.parseDouble(kv[1].trim())) != null) {
                    throw new IllegalArgumentException("best_neighborhood: " + joints + " joints given twice");
                }
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("best_neighborhood: '" + item.trim()
                        + "' is not joints=k_N, e.g. 3=6", e);
            }
        }
        return new BestNeighborhoods(map);
    }

    /** {@return {@code N=KN,...} sorted by joints, empty for {@link #NONE}} */
    @Override
    public String toString() {
        List<String> parts = new ArrayList<>();
        byJoints.forEach((n, kN) -> parts.add(n + "=" + kN));
        return String.join(",", parts);
    }
}
