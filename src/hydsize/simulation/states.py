"""Named states, derived signals and packed-parameter slots of the circuit model (docs/model.md §3).

The compiled right-hand side works on flat float64 arrays; these module constants name every
slot so no code says ``y[7]``.  numba reads module-level integers as compile-time constants.
"""

from __future__ import annotations

# --- state vector (docs/model.md §3, "one possible choice", plus the compressibility integral) ---
X_C = 0  #: cylinder position x_c from mid-stroke [m], + = extension
V_C = 1  #: cylinder velocity v_c [m/s]
P_A = 2  #: chamber A pressure p_A [Pa gauge]
P_B = 3  #: chamber B pressure p_B [Pa gauge]
U_C = 4  #: spool signal U_c [V]
DU_C = 5  #: spool signal rate dU_c/dt [V/s]
E_INT = 6  #: controller integral ∫e dt [m·s]
P_S = 7  #: system (supply) pressure p_S [Pa gauge]
P_T = 8  #: reservoir pressure p_T [Pa gauge]
X_R = 9  #: bootstrap piston position x_R [m], + grows the reservoir
V_R = 10  #: bootstrap piston velocity [m/s]
V_ACC = 11  #: accumulator fluid volume V_acc [m³]
P_RV = 12  #: relief valve chamber pressure p_rv [Pa gauge]
X_RV = 13  #: relief poppet opening x_rv [m] (< 0: pressed into the seat)
V_RV = 14  #: relief poppet velocity [m/s]
P_IN = 15  #: pump suction chamber pressure p_in [Pa gauge] (the pump inlet pressure)
P_OUT = 16  #: pump delivery chamber pressure p_out [Pa gauge]
V_COMP = 17  #: ∫ Σ_i V_i ṗ_i / β dt over all oil nodes [m³] (volume balance bookkeeping)
EPS_PUMP = 18  #: pump swash-plate (displacement) fraction ε [-]; 1 and constant if fixed
V_LOST = 19  #: ∫ q_ext dt: fluid that left the circuit by an external leak [m³] (events)
Z_R = 20  #: deflection z of the bootstrap piston's seal contacts [m] (components/seal.py (3))
N_STATES = 21

STATE_NAMES = ("x_c", "v_c", "p_A", "p_B", "U_c", "dU_c", "e_int", "p_S", "p_T", "x_R",
               "v_R", "V_acc", "p_rv", "x_rv", "v_rv", "p_in", "p_out", "V_comp", "eps_pump",
               "V_lost", "z_R")
STATE_UNITS = ("m", "m/s", "Pa", "Pa", "V", "V/s", "m*s", "Pa", "Pa", "m", "m/s", "m**3", "Pa",
               "m", "m/s", "Pa", "Pa", "m**3", "1", "m**3", "m")
#: Nominal magnitude of each state; the absolute tolerance is atol × this [state unit].
STATE_SCALES = (1e-2, 1e-1, 1e6, 1e6, 1.0, 1e3, 1e-2, 1e6, 1e5, 1e-2, 1e-2, 1e-4, 1e6, 1e-4,
                1e-1, 1e5, 1e6, 1e-6, 1.0, 1e-6, 1e-5)

# --- derived signals (computed by the same function as the derivatives) ---
S_X_REF = 0  #: position reference [m]
S_U_N = 1  #: valve command U_n after the limit [V]
S_LOAD = 2  #: external load F_L [N]
S_Q_GEO = 3  #: pump geometric flow D n [m³/s]
S_Q_PUMP = 4  #: pump delivery into node S [m³/s]
S_Q_LEAK = 5  #: pump internal leakage [m³/s]
S_Q_SUCTION = 6  #: suction flow reservoir → pump [m³/s]
S_Q_RELIEF_IN = 7  #: relief inlet flow S → chamber [m³/s]
S_Q_RELIEF = 8  #: relief flow through the seat chamber → T [m³/s]
S_Q_ACC = 9  #: accumulator inflow [m³/s]
S_Q_PA = 10  #: valve edge P→A [m³/s]
S_Q_AT = 11  #: valve edge A→T [m³/s]
S_Q_PB = 12  #: valve edge P→B [m³/s]
S_Q_BT = 13  #: valve edge B→T [m³/s]
S_Q_PILOT = 14  #: pilot leakage S→T [m³/s]
S_P_GAS = 15  #: accumulator gas pressure [Pa gauge]
S_FRICTION = 16  #: cylinder friction force [N]
S_FORCE = 17  #: hydraulic force on the piston p_A A_A − p_B A_B [N]
S_V_A = 18  #: chamber A volume incl. line [m³]
S_V_B = 19  #: chamber B volume incl. line [m³]
S_V_S = 20  #: node S volume [m³]
S_V_T = 21  #: node T volume [m³]
S_OPENING = 22  #: valve opening u [-]
S_F_SEAL = 23  #: bootstrap-piston seal friction force [N], opposing v_R (seal.py (4))
S_P_PUMP = 24  #: hydraulic power of the pump's displacement (p_out − p_in) ε D n [W]
S_Q_EXT = 25  #: external leak S → outside [m³/s] (events)
N_SIGNALS = 26
#: Work slots after the signals, written only when ``sig`` is longer than N_SIGNALS (the
#: solver's array; results never carry them): the terms V_i ṗ_i of each oil node and the
#: accumulator's V_acc ṗ_gas, whose sum over β is dV_comp/dt.  The sparse Jacobian
#: (simulation/jacobian.py) differences them one by one.
W_COMP_A = N_SIGNALS
W_COMP_B = N_SIGNALS + 1
W_COMP_S = N_SIGNALS + 2
W_COMP_T = N_SIGNALS + 3
W_COMP_RV = N_SIGNALS + 4
W_COMP_IN = N_SIGNALS + 5
W_COMP_OUT = N_SIGNALS + 6
W_COMP_ACC = N_SIGNALS + 7
N_WORK = N_SIGNALS + 8

SIGNAL_NAMES = ("x_ref", "U_n", "F_L", "q_pump_geometric", "q_pump", "q_pump_leak",
                "q_suction", "q_relief_in", "q_relief", "q_acc", "q_PA", "q_AT", "q_PB", "q_BT",
                "q_pilot", "p_gas", "F_friction", "F_hydraulic", "V_A", "V_B", "V_S", "V_T",
                "u_valve", "F_reservoir_seal", "pump_power", "q_external_leak")
SIGNAL_UNITS = ("m", "V", "N", "m**3/s", "m**3/s", "m**3/s", "m**3/s", "m**3/s", "m**3/s",
                "m**3/s", "m**3/s", "m**3/s", "m**3/s", "m**3/s", "m**3/s", "Pa", "N", "N",
                "m**3", "m**3", "m**3", "m**3", "1", "N", "W", "m**3/s")

# --- packed parameter vector ---
K_BETA = 0
K_AREA = 1  #: area A_A of chamber A [m²]
K_STROKE = 2
K_MASS = 3
K_V_A0 = 4  #: dead volume + line, chamber A
K_V_B0 = 5
K_FV = 6
K_FMODEL = 7
K_FBLEND = 8
K_K_EDGE = 9  #: edge coefficient of the A edges (P→A, A→T) K_edge,A [m³/(s·√Pa)]
K_K_LEAK = 10  #: orifice-law internal leakage K_vin,A of each A edge [m³/(s·√Pa)] (0: laminar)
K_K_PILOT = 11
K_OMEGA_V = 12
K_XI_V = 13
K_U_NOM = 14
K_ACC_V0 = 15
K_ACC_P0 = 16  #: gas pressure at the gas law's reference state, ABSOLUTE [Pa] (issue 19)
K_ACC_GAMMA = 17
K_ACC_COEF = 18  #: c_d A_acc √(2/ρ)
K_PUMP_D = 19
K_PUMP_N = 20
K_PUMP_KLEAK = 21
K_PUMP_SUC_COEF = 22
K_PUMP_OUT_COEF = 23
K_PUMP_V_IN = 24
K_PUMP_V_OUT = 25
K_PUMP_RAMP = 26
K_RV_ORI_COEF = 27
K_RV_CD_SQ = 28  #: c_d √(2/ρ), multiplies the seat area A_t
K_RV_MASS = 29
K_RV_VOL = 30
K_RV_D = 31
K_RV_ALPHA = 32
K_RV_K = 33
K_RV_X0 = 34
K_RV_B = 35
K_R_AT = 36
K_R_AS = 37
K_R_MASS = 38
K_R_STROKE = 39
K_R_V_T0 = 40  #: dead volume + return line
K_R_V_HP0 = 41
K_R_B = 42
K_V_S_LINE = 43
K_KP = 44
K_KI = 45
K_UMAX = 46
K_P_AMB = 47
K_P_TR = 48
K_STOP_K = 49
K_SEAT_K = 50
K_STOP_ZETA = 51
K_STOP_DEPTH = 52
K_ACC_EMPTY = 53
K_LOAD_CONST = 54  #: constant load force used when the scenario has no load column
K_RV_AREA_LAW = 55  #: relief poppet area law: 0 seat area, 1 thesis (3.27)
K_RV_JET_CD = 56  #: c_d of the relief jet force, 0 when the flow force is off
K_R_FC = 57  #: unused since issue 19 (was a constant seal friction; now K_R_FPR_T …)
K_R_FS = 58  #: unused since issue 19 (now K_R_RATIO)
K_R_VS = 59  #: Stribeck velocity of the bootstrap seals v_S [m/s]
K_R_BV = 60  #: bootstrap seal viscous coefficient σ_2 [N·s/m]
K_R_VREG = 61  #: unused since issue 19 (was the tanh regularisation velocity)
K_PUMP_RIPPLE = 62  #: relative chamber-volume ripple amplitude (0: off)
K_PUMP_V0 = 63  #: pump chamber volume V_P0 alone [m³]
K_ACC_OIL_COMP = 64  #: 1: oil compressibility inside the accumulator (3.15), 0: off
K_PUMP_CONTROL = 65  #: 0 fixed displacement, 1 pressure compensated
K_PUMP_PC = 66  #: compensator setting p_c [Pa gauge]
K_PUMP_PC_BAND = 67  #: compensator band Δp_c [Pa]
K_PUMP_PC_TAU = 68  #: swash-plate time constant τ_c [s]
K_SUC_LEN = 69  #: suction line length L [m] (0: no line loss)
K_SUC_BORE = 70  #: suction line bore D [m]
K_SUC_ROUGH = 71  #: suction line wall roughness ε [m]
K_NU = 72  #: fluid kinematic viscosity ν [m²/s]
K_RHO = 73  #: fluid density ρ [kg/m³]
K_RV_SPRING_CHAMBER = 74  #: 1: relief spring chamber drained to T (p_T on the poppet), 0: vented
K_AREA_B = 75  #: area A_B of chamber B [m²] (= K_AREA for a double-rod cylinder)
K_K_EDGE_B = 76  #: edge coefficient of the B edges (P→B, B→T) K_edge,B [m³/(s·√Pa)]
K_K_LEAK_B = 77  #: orifice-law internal leakage K_vin,B of each B edge [m³/(s·√Pa)]
K_LOAD_MODE = 78  #: 0 constant load (retraction aided), 1 the load opposes every move
K_LOAD_RET = 79  #: load opposing retraction F_R [N] (pushes +x_c) with K_LOAD_MODE = 1
K_R_FPR_T = 80  #: reservoir-piston seal preload friction F_pr [N] (seal.py (1))
K_R_FCP_T = 81  #: reservoir-piston seal pressure coefficient f [N/Pa] (× |p_T|)
K_R_FPR_S = 82  #: high-pressure-piston seal preload friction F_pr [N]
K_R_FCP_S = 83  #: high-pressure-piston seal pressure coefficient f [N/Pa] (× |p_S|)
K_R_RATIO = 84  #: breakaway over running friction F_S/F_C of the bootstrap seals [-]
K_R_SIGMA0 = 85  #: contact stiffness σ_0 of the bootstrap seals [N/m] (seal.py (3))
K_R_SIGMA1 = 86  #: contact damping σ_1 of the bootstrap seals [N·s/m] (seal.py (4))
K_R_DELTA = 87  #: pre-sliding displacement δ of the bootstrap seals [m]
K_ACC_VGREF = 88  #: gas volume at the gas law's reference state [m³] (with K_ACC_P0)
K_K_LEAK_LAM = 89  #: laminar internal leakage K_lam,A of each A edge q/Δp [m³/(s·Pa)] (ν-scaled)
K_K_LEAK_LAM_B = 90  #: laminar internal leakage K_lam,B of each B edge [m³/(s·Pa)] (ν-scaled)
N_PARAMS = 91
#: The event table (simulation/events.py) follows the parameters: q[K_EVENTS] = number of
#: events n, then n rows of (kind, t0, t1, value).
K_EVENTS = N_PARAMS
