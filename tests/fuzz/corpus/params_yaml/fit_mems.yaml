tool: {name: sensornoise, version: 0.1.0}
recording: {path: /tmp/tmp.2N3t8034Q1/m.h5, sample_rate_hz: 10, samples: 3000}
conventions: values in the signal's units and seconds; white.density = N, the ARW/VRW coefficient (AV = N^2/tau; sqrt of the two-sided PSD; one-sided PSD level 2 N^2); gauss_markov sigma is the stationary std, tau_c_s the correlation time; random_walk.density = K (AV = K^2 tau/3); the kalman block is derived from the terms and recomputed when the file is read
channels:
  gyro/x:
    units: rad/s
    bias: {value: -0.00203427431}
    white: {density: 0.0001487219547, density_stderr: 1.908993815e-06}
    classical:
      N: 0.000153531022
      N_tau_s: 1.13137085
      conventional:
        - convention: IEEE-952 N = sqrt of the two-sided PSD (AV = N^2/tau); one-sided density is sqrt(2) N
          name: ARW
          unit: deg/sqrt(h)
          value: 0.5278007751
      method: "IEEE 952 read-off: N from the -1/2 line at tau = 1 s, B = ADEV minimum / 0.664, K from the +1/2 line at tau = 3 s"
    fit:
      candidates:
        - clean: true
          criterion: -295.9653103
          note: ""
          objective: 91.02599556
          parameters: 1
          spec: quantization
        - clean: true
          criterion: -400.803793
          note: selected
          objective: 7.29817408
          parameters: 1
          spec: white
        - clean: true
          criterion: -337.0546144
          note: ""
          objective: 36.40341103
          parameters: 1
          spec: bias_instability
        - clean: false
          criterion: -391.1490689
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 8.682315225
          parameters: 2
          spec: gm
        - clean: true
          criterion: -364.499568
          note: ""
          objective: 35.25523383
          parameters: 1
          spec: random_walk
        - clean: true
          criterion: -365.0256118
          note: ""
          objective: 35.0572908
          parameters: 1
          spec: rate_ramp
        - clean: true
          criterion: -392.8001403
          note: ""
          objective: 7.303878774
          parameters: 2
          spec: quantization+white
        - clean: true
          criterion: -392.5657175
          note: ""
          objective: 5.642463512
          parameters: 2
          spec: white+bias_instability
        - clean: true
          criterion: -385.3546403
          note: ""
          objective: 5.873570335
          parameters: 3
          spec: white+gm
        - clean: true
          criterion: -392.4988041
          note: ""
          objective: 6.18622781
          parameters: 2
          spec: white+random_walk
        - clean: true
          criterion: -392.6927739
          note: ""
          objective: 6.385223802
          parameters: 2
          spec: white+rate_ramp
        - clean: true
          criterion: -296.1873449
          note: ""
          objective: 83.66657714
          parameters: 2
          spec: quantization+rate_ramp
        - clean: false
          criterion: -329.0388414
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 36.40818598
          parameters: 2
          spec: bias_instability+rate_ramp
        - clean: false
          criterion: -382.8559357
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 7.931412618
          parameters: 3
          spec: gm+rate_ramp
        - clean: false
          criterion: -356.4930961
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 35.25532676
          parameters: 2
          spec: random_walk+rate_ramp
        - clean: true
          criterion: -314.9388149
          note: ""
          objective: 61.54797911
          parameters: 2
          spec: quantization+random_walk
        - clean: false
          criterion: -328.9748288
          note: random_walk.density at its lower bound (term not supported)
          objective: 36.44071327
          parameters: 2
          spec: bias_instability+random_walk
        - clean: false
          criterion: -382.7364343
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 7.808260488
          parameters: 3
          spec: gm+random_walk
        - clean: true
          criterion: -384.5615854
          note: ""
          objective: 5.595354827
          parameters: 3
          spec: quantization+white+bias_instability
        - clean: true
          criterion: -379.4371697
          note: ""
          objective: 3.814646716
          parameters: 4
          spec: quantization+white+gm
        - clean: true
          criterion: -384.5057661
          note: ""
          objective: 6.197736362
          parameters: 3
          spec: quantization+white+random_walk
        - clean: true
          criterion: -384.6977603
          note: ""
          objective: 6.396148339
          parameters: 3
          spec: quantization+white+rate_ramp
        - clean: true
          criterion: -384.5065437
          note: ""
          objective: 5.672563886
          parameters: 3
          spec: white+bias_instability+rate_ramp
        - clean: true
          criterion: -377.1076148
          note: ""
          objective: 5.273051592
          parameters: 4
          spec: white+gm+rate_ramp
        - clean: false
          criterion: -384.4923843
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 6.186225888
          parameters: 3
          spec: white+random_walk+rate_ramp
        - clean: true
          criterion: -377.027264
          note: ""
          objective: 5.204375993
          parameters: 4
          spec: white+bias_instability+gm
        - clean: true
          criterion: -384.5253982
          note: ""
          objective: 5.665874526
          parameters: 3
          spec: white+bias_instability+random_walk
      discrepancy: 0
      effective_points: 10
      iterations: 8
      message: "Parameter tolerance reached. Relative step_norm: 7.558166e-13 <= 1.000000e-10."
      method: weighted least squares of the overlapping Allan variance in linear space, weights from the EDF at the current model, iteratively re-weighted
      model_adev: [0.0004703001148, 0.0003325524004, 0.0002351500574, 0.0001662762002, 0.0001175750287, 8.31381001e-05, 5.878751435e-05, 4.156905005e-05, 2.939375718e-05, 2.078452502e-05]
      objective: 7.29817408
      psd_fit:
        agree: true
        noise_model:
          bias:
            value: 0
          white:
            density: 0.0001490798539
        parameters:
          - agree: true
            allan: 0.0001487219547
            identifiable_from_psd: true
            name: white.density
            psd: 0.0001490798539
            z: -0.1331372932
        summary: Allan and PSD fits agree within 3.0 sigma
        termination: CONVERGENCE
        threshold_z: 3
        usable: true
      quality:
        accept_high: [1.1, 1.1, 1.1, 1.1, 1.1, 1.117641067, 1.167414561, 1.240048132, 1.395295123, 1.595543548]
        accept_low: [0.9, 0.9, 0.9, 0.9, 0.9, 0.8821862277, 0.8322735022, 0.7594775641, 0.6050401222, 0.4136514057]
        confidence: 0.95
        floor: 0.1
        inside: [true, true, true, true, true, true, true, true, true, true]
        judged: 10
        outside: 0
        ratio: [0.9978807123, 0.9819912837, 1.006364373, 1.033910101, 1.030764217, 0.9707629466, 0.9627449308, 1.131724085, 1.114108017, 1.241177587]
        worst_ratio: 1.241177587
        worst_tau_s: 51.2
      selection_reason: "'white' has the lowest BIC_w = chi2_w + ln det Sigma + k ln(n) = -400.803793 among the clean candidates; runner-up 'quantization+white' at +8.003653"
      spec: white
      termination: CONVERGENCE
      usable: true
    kalman:
      states: [constant]
      continuous:
        F: [[0]]
        G: [[0]]
        Q: [[0]]
        R: 2.21182198e-08
      discrete:
        dt_s: 0.1
        Phi: [[1]]
        Qd: [[0]]
        H: [[1]]
        R: 2.21182198e-07
      steady_state: {bias_gain: 0, time_constant_s: .inf, innovation_variance: 2.21182198e-07}
  gyro/y:
    units: rad/s
    bias: {value: 2.502430211e-05}
    white: {density: 0.0001656055999, density_stderr: 2.125712149e-06}
    classical:
      N: 0.0001639361387
      N_tau_s: 4.5254834
      conventional:
        - convention: IEEE-952 N = sqrt of the two-sided PSD (AV = N^2/tau); one-sided density is sqrt(2) N
          name: ARW
          unit: deg/sqrt(h)
          value: 0.5635709316
      method: "IEEE 952 read-off: N from the -1/2 line at tau = 1 s, B = ADEV minimum / 0.664, K from the +1/2 line at tau = 3 s"
    fit:
      candidates:
        - clean: true
          criterion: -295.4731892
          note: ""
          objective: 88.93955269
          parameters: 1
          spec: quantization
        - clean: true
          criterion: -399.6204468
          note: selected
          objective: 4.180297438
          parameters: 1
          spec: white
        - clean: true
          criterion: -336.1182242
          note: ""
          objective: 33.85829048
          parameters: 1
          spec: bias_instability
        - clean: false
          criterion: -386.0896482
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 9.402591999
          parameters: 2
          spec: gm
        - clean: true
          criterion: -362.1543656
          note: ""
          objective: 34.87116974
          parameters: 1
          spec: random_walk
        - clean: true
          criterion: -362.2903191
          note: ""
          objective: 35.16597448
          parameters: 1
          spec: rate_ramp
        - clean: true
          criterion: -394.4648105
          note: ""
          objective: 2.004088075
          parameters: 2
          spec: quantization+white
        - clean: true
          criterion: -391.3762816
          note: ""
          objective: 3.965062931
          parameters: 2
          spec: white+bias_instability
        - clean: true
          criterion: -383.1876666
          note: ""
          objective: 3.575418729
          parameters: 3
          spec: white+gm
        - clean: true
          criterion: -391.2015444
          note: ""
          objective: 3.563624004
          parameters: 2
          spec: white+random_walk
        - clean: true
          criterion: -391.2507556
          note: ""
          objective: 3.483848325
          parameters: 2
          spec: white+rate_ramp
        - clean: false
          criterion: -288.6357145
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 87.79339649
          parameters: 2
          spec: quantization+rate_ramp
        - clean: false
          criterion: -328.1053336
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 33.86096121
          parameters: 2
          spec: bias_instability+rate_ramp
        - clean: false
          criterion: -377.6760847
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 8.832552018
          parameters: 3
          spec: gm+rate_ramp
        - clean: false
          criterion: -354.1479811
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 34.87118432
          parameters: 2
          spec: random_walk+rate_ramp
        - clean: true
          criterion: -320.0370418
          note: ""
          objective: 57.56705248
          parameters: 2
          spec: quantization+random_walk
        - clean: false
          criterion: -328.0604605
          note: random_walk.density at its lower bound (term not supported)
          objective: 33.87937542
          parameters: 2
          spec: bias_instability+random_walk
        - clean: false
          criterion: -377.7522936
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 8.939107605
          parameters: 3
          spec: gm+random_walk
        - clean: true
          criterion: -386.0538895
          note: ""
          objective: 1.337596186
          parameters: 3
          spec: quantization+white+bias_instability
        - clean: true
          criterion: -378.4111109
          note: ""
          objective: 1.663598809
          parameters: 4
          spec: quantization+white+gm
        - clean: true
          criterion: -386.1118678
          note: ""
          objective: 1.148363519
          parameters: 3
          spec: quantization+white+random_walk
        - clean: true
          criterion: -386.2283665
          note: ""
          objective: 1.103175835
          parameters: 3
          spec: quantization+white+rate_ramp
        - clean: false
          criterion: -375.3781001
          note: gauss_markov[0].sigma at its lower bound (term not supported)
          objective: 3.969645595
          parameters: 4
          spec: white+bias_instability+gm
        - clean: false
          criterion: -383.1952148
          note: bias_instability.b at its lower bound (term not supported)
          objective: 3.563624308
          parameters: 3
          spec: white+bias_instability+random_walk
        - clean: false
          criterion: -383.2443639
          note: bias_instability.b at its lower bound (term not supported)
          objective: 3.483847975
          parameters: 3
          spec: white+bias_instability+rate_ramp
        - clean: false
          criterion: -375.2378354
          note: gauss_markov[0].sigma at its lower bound (term not supported)
          objective: 3.483847873
          parameters: 4
          spec: white+gm+rate_ramp
        - clean: false
          criterion: -383.2441422
          note: random_walk.density at its lower bound (term not supported)
          objective: 3.483847729
          parameters: 3
          spec: white+random_walk+rate_ramp
      discrepancy: 0
      effective_points: 10
      iterations: 7
      message: "Parameter tolerance reached. Relative step_norm: 1.338506e-13 <= 1.000000e-10."
      method: weighted least squares of the overlapping Allan variance in linear space, weights from the EDF at the current model, iteratively re-weighted
      model_adev: [0.0005236908889, 0.0003703053788, 0.0002618454444, 0.0001851526894, 0.0001309227222, 9.25763447e-05, 6.546136111e-05, 4.628817235e-05, 3.273068056e-05, 2.314408617e-05]
      objective: 4.180297438
      psd_fit:
        agree: true
        noise_model:
          bias:
            value: 0
          white:
            density: 0.0001663664378
        parameters:
          - agree: true
            allan: 0.0001656055999
            identifiable_from_psd: true
            name: white.density
            psd: 0.0001663664378
            z: -0.253896959
        summary: Allan and PSD fits agree within 3.0 sigma
        termination: CONVERGENCE
        threshold_z: 3
        usable: true
      quality:
        accept_high: [1.1, 1.1, 1.1, 1.1, 1.1, 1.117641067, 1.167414561, 1.271376389, 1.445691884, 1.675035849]
        accept_low: [0.9, 0.9, 0.9, 0.9, 0.9, 0.8821862277, 0.8322735022, 0.7281361776, 0.555682427, 0.3428398517]
        confidence: 0.95
        floor: 0.1
        inside: [true, true, true, true, true, true, true, true, true, true]
        judged: 10
        outside: 0
        ratio: [1.013533216, 0.9886567307, 0.9802306228, 0.9916510985, 0.9758782375, 0.9899869276, 0.9898511846, 0.9241662103, 0.9821660533, 1.182874355]
        worst_ratio: 1.182874355
        worst_tau_s: 51.2
      selection_reason: "'white' has the lowest BIC_w = chi2_w + ln det Sigma + k ln(n) = -399.620447 among the clean candidates; runner-up 'quantization+white' at +5.155636"
      spec: white
      termination: CONVERGENCE
      usable: true
    kalman:
      states: [constant]
      continuous:
        F: [[0]]
        G: [[0]]
        Q: [[0]]
        R: 2.742521471e-08
      discrete:
        dt_s: 0.1
        Phi: [[1]]
        Qd: [[0]]
        H: [[1]]
        R: 2.742521471e-07
      steady_state: {bias_gain: 0, time_constant_s: .inf, innovation_variance: 2.742521471e-07}
  gyro/z:
    units: rad/s
    bias: {value: 0.002037905877}
    white: {density: 0.0001817296701, density_stderr: 2.332680585e-06}
    classical:
      N: 0.0001725232799
      N_tau_s: 4.5254834
      conventional:
        - convention: IEEE-952 N = sqrt of the two-sided PSD (AV = N^2/tau); one-sided density is sqrt(2) N
          name: ARW
          unit: deg/sqrt(h)
          value: 0.5930913483
      method: "IEEE 952 read-off: N from the -1/2 line at tau = 1 s, B = ADEV minimum / 0.664, K from the +1/2 line at tau = 3 s"
    fit:
      candidates:
        - clean: true
          criterion: -295.1977844
          note: ""
          objective: 88.74835271
          parameters: 1
          spec: quantization
        - clean: true
          criterion: -397.622838
          note: selected
          objective: 2.461458364
          parameters: 1
          spec: white
        - clean: true
          criterion: -335.8232121
          note: ""
          objective: 33.85361695
          parameters: 1
          spec: bias_instability
        - clean: false
          criterion: -387.2584057
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 4.560775171
          parameters: 2
          spec: gm
        - clean: true
          criterion: -361.9029827
          note: ""
          objective: 35.10252839
          parameters: 1
          spec: random_walk
        - clean: true
          criterion: -362.3832639
          note: ""
          objective: 34.74463946
          parameters: 1
          spec: rate_ramp
        - clean: true
          criterion: -389.919294
          note: ""
          objective: 2.34419401
          parameters: 2
          spec: quantization+white
        - clean: false
          criterion: -389.6164703
          note: bias_instability.b at its lower bound (term not supported)
          objective: 2.461458336
          parameters: 2
          spec: white+bias_instability
        - clean: false
          criterion: -381.6101029
          note: gauss_markov[0].sigma at its lower bound (term not supported)
          objective: 2.461458365
          parameters: 3
          spec: white+gm
        - clean: false
          criterion: -389.6164704
          note: random_walk.density at its lower bound (term not supported)
          objective: 2.461458361
          parameters: 2
          spec: white+random_walk
        - clean: false
          criterion: -389.6164703
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 2.461458319
          parameters: 2
          spec: white+rate_ramp
        - clean: false
          criterion: -287.4927315
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 88.45851247
          parameters: 2
          spec: quantization+rate_ramp
        - clean: false
          criterion: -327.8168445
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 33.85361695
          parameters: 2
          spec: bias_instability+rate_ramp
        - clean: false
          criterion: -379.252035
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 4.560768863
          parameters: 3
          spec: gm+rate_ramp
        - clean: false
          criterion: -353.8966026
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 35.10253994
          parameters: 2
          spec: random_walk+rate_ramp
        - clean: false
          criterion: -287.4583354
          note: random_walk.density at its lower bound (term not supported)
          objective: 88.49572764
          parameters: 2
          spec: quantization+random_walk
        - clean: false
          criterion: -327.8168445
          note: random_walk.density at its lower bound (term not supported)
          objective: 33.85361697
          parameters: 2
          spec: bias_instability+random_walk
        - clean: false
          criterion: -379.2520352
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 4.560769184
          parameters: 3
          spec: gm+random_walk
        - clean: false
          criterion: -381.9129246
          note: bias_instability.b at its lower bound (term not supported)
          objective: 2.344193219
          parameters: 3
          spec: quantization+white+bias_instability
        - clean: true
          criterion: -374.1763115
          note: ""
          objective: 2.316114831
          parameters: 4
          spec: quantization+white+gm
        - clean: false
          criterion: -381.912932
          note: random_walk.density at its lower bound (term not supported)
          objective: 2.344196221
          parameters: 3
          spec: quantization+white+random_walk
        - clean: false
          criterion: -381.9129319
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 2.344196142
          parameters: 3
          spec: quantization+white+rate_ramp
        - clean: true
          criterion: -382.1831306
          note: ""
          objective: 2.316468828
          parameters: 3
          spec: quantization+gm
      discrepancy: 0
      effective_points: 10
      iterations: 8
      message: "Parameter tolerance reached. Relative step_norm: 7.966082e-12 <= 1.000000e-10."
      method: weighted least squares of the overlapping Allan variance in linear space, weights from the EDF at the current model, iteratively re-weighted
      model_adev: [0.0005746796759, 0.0004063598958, 0.0002873398379, 0.0002031799479, 0.000143669919, 0.000101589974, 7.183495949e-05, 5.079498698e-05, 3.591747974e-05, 2.539749349e-05]
      objective: 2.461458364
      psd_fit:
        agree: true
        noise_model:
          bias:
            value: 0
          white:
            density: 0.0001808826055
        parameters:
          - agree: true
            allan: 0.0001817296701
            identifiable_from_psd: true
            name: white.density
            psd: 0.0001808826055
            z: 0.2587860616
        summary: Allan and PSD fits agree within 3.0 sigma
        termination: CONVERGENCE
        threshold_z: 3
        usable: true
      quality:
        accept_high: [1.1, 1.1, 1.1, 1.1, 1.1, 1.117641067, 1.167414561, 1.240048132, 1.349470273, 1.525131777]
        accept_low: [0.9, 0.9, 0.9, 0.9, 0.9, 0.8821862277, 0.8322735022, 0.7594775641, 0.6503387052, 0.4792936804]
        confidence: 0.95
        floor: 0.1
        inside: [true, true, true, true, true, true, true, true, true, true]
        judged: 10
        outside: 0
        ratio: [1.003385559, 0.997711011, 1.003771209, 1.008080946, 0.9987585437, 0.9486093366, 0.9500716104, 0.9124813463, 0.8111909954, 0.6596902124]
        worst_ratio: 0.6596902124
        worst_tau_s: 51.2
      selection_reason: "'white' has the lowest BIC_w = chi2_w + ln det Sigma + k ln(n) = -397.622838 among the clean candidates; runner-up 'quantization+white' at +7.703544"
      spec: white
      termination: CONVERGENCE
      usable: true
    kalman:
      states: [constant]
      continuous:
        F: [[0]]
        G: [[0]]
        Q: [[0]]
        R: 3.302567299e-08
      discrete:
        dt_s: 0.1
        Phi: [[1]]
        Qd: [[0]]
        H: [[1]]
        R: 3.302567299e-07
      steady_state: {bias_gain: 0, time_constant_s: .inf, innovation_variance: 3.302567299e-07}
  accel/x:
    units: m/s^2
    bias: {value: 0.04993211447}
    white: {density: 0.001012911591, density_stderr: 1.300172504e-05}
    classical:
      N: 0.001035218301
      N_tau_s: 2.2627417
      conventional:
        - convention: IEEE-952 N = sqrt of the two-sided PSD (AV = N^2/tau); one-sided density is sqrt(2) N
          name: VRW
          unit: m/s/sqrt(h)
          value: 0.06211309806
        - convention: IEEE-952 N = sqrt of the two-sided PSD (AV = N^2/tau); one-sided density is sqrt(2) N
          name: noise density
          unit: ug/sqrt(Hz)
          value: 105.5628885
      method: "IEEE 952 read-off: N from the -1/2 line at tau = 1 s, B = ADEV minimum / 0.664, K from the +1/2 line at tau = 3 s"
    fit:
      candidates:
        - clean: true
          criterion: -221.5319748
          note: ""
          objective: 89.47348002
          parameters: 1
          spec: quantization
        - clean: true
          criterion: -326.8259893
          note: selected
          objective: 4.535748235
          parameters: 1
          spec: white
        - clean: true
          criterion: -261.8575627
          note: ""
          objective: 34.91264166
          parameters: 1
          spec: bias_instability
        - clean: false
          criterion: -315.1834085
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 7.877766187
          parameters: 2
          spec: gm
        - clean: true
          criterion: -288.4713275
          note: ""
          objective: 35.33878989
          parameters: 1
          spec: random_walk
        - clean: true
          criterion: -289.0902904
          note: ""
          objective: 35.01884392
          parameters: 1
          spec: rate_ramp
        - clean: true
          criterion: -319.9626387
          note: ""
          objective: 3.817805118
          parameters: 2
          spec: quantization+white
        - clean: true
          criterion: -318.2341381
          note: ""
          objective: 4.07525837
          parameters: 2
          spec: white+bias_instability
        - clean: true
          criterion: -310.5688924
          note: ""
          objective: 4.316500891
          parameters: 3
          spec: white+gm
        - clean: true
          criterion: -318.3071774
          note: ""
          objective: 4.089685157
          parameters: 2
          spec: white+random_walk
        - clean: true
          criterion: -318.4798918
          note: ""
          objective: 4.166961047
          parameters: 2
          spec: white+rate_ramp
        - clean: false
          criterion: -214.8483286
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 88.17520555
          parameters: 2
          spec: quantization+rate_ramp
        - clean: false
          criterion: -253.8450905
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 34.9147155
          parameters: 2
          spec: bias_instability+rate_ramp
        - clean: false
          criterion: -306.7550806
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 7.601307988
          parameters: 3
          spec: gm+rate_ramp
        - clean: false
          criterion: -280.4649443
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 35.3388039
          parameters: 2
          spec: random_walk+rate_ramp
        - clean: true
          criterion: -246.6154715
          note: ""
          objective: 55.4351707
          parameters: 2
          spec: quantization+random_walk
        - clean: false
          criterion: -253.8032566
          note: random_walk.density at its lower bound (term not supported)
          objective: 34.92896823
          parameters: 2
          spec: bias_instability+random_walk
        - clean: false
          criterion: -306.6005608
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 7.569190734
          parameters: 3
          spec: gm+random_walk
        - clean: true
          criterion: -311.2365119
          note: ""
          objective: 2.935919081
          parameters: 3
          spec: quantization+white+bias_instability
        - clean: true
          criterion: -304.0653553
          note: ""
          objective: 2.635311259
          parameters: 4
          spec: quantization+white+gm
        - clean: true
          criterion: -311.459042
          note: ""
          objective: 3.243200345
          parameters: 3
          spec: quantization+white+random_walk
        - clean: true
          criterion: -311.6570282
          note: ""
          objective: 3.369394387
          parameters: 3
          spec: quantization+white+rate_ramp
        - clean: true
          criterion: -310.2276379
          note: ""
          objective: 4.065199304
          parameters: 3
          spec: white+bias_instability+rate_ramp
        - clean: false
          criterion: -302.4707978
          note: gauss_markov[0].sigma at its lower bound (term not supported)
          objective: 4.166973402
          parameters: 4
          spec: white+gm+rate_ramp
        - clean: false
          criterion: -310.300802
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 4.089685178
          parameters: 3
          spec: white+random_walk+rate_ramp
        - clean: true
          criterion: -310.2299349
          note: ""
          objective: 4.062166844
          parameters: 3
          spec: white+bias_instability+random_walk
        - clean: true
          criterion: -302.1533922
          note: ""
          objective: 4.024072429
          parameters: 4
          spec: white+gm+random_walk
      discrepancy: 0
      effective_points: 10
      iterations: 8
      message: "Parameter tolerance reached. Relative step_norm: 1.022672e-12 <= 1.000000e-10."
      method: weighted least squares of the overlapping Allan variance in linear space, weights from the EDF at the current model, iteratively re-weighted
      model_adev: [0.003203107695, 0.002264939172, 0.001601553848, 0.001132469586, 0.0008007769238, 0.000566234793, 0.0004003884619, 0.0002831173965, 0.0002001942309, 0.0001415586983]
      objective: 4.535748235
      psd_fit:
        agree: true
        noise_model:
          bias:
            value: 0
          white:
            density: 0.001012777304
        parameters:
          - agree: true
            allan: 0.001012911591
            identifiable_from_psd: true
            name: white.density
            psd: 0.001012777304
            z: 0.007343875048
        summary: Allan and PSD fits agree within 3.0 sigma
        termination: CONVERGENCE
        threshold_z: 3
        usable: true
      quality:
        accept_high: [1.1, 1.1, 1.1, 1.1, 1.1, 1.117641067, 1.167414561, 1.271376389, 1.395295123, 1.595543548]
        accept_low: [0.9, 0.9, 0.9, 0.9, 0.9, 0.8821862277, 0.8322735022, 0.7281361776, 0.6050401222, 0.4136514057]
        confidence: 0.95
        floor: 0.1
        inside: [true, true, true, true, true, true, true, true, true, true]
        judged: 10
        outside: 0
        ratio: [1.009504816, 0.9945656126, 0.9701105262, 0.9854245958, 1.026071054, 1.017989655, 0.9619007574, 1.043534342, 1.081641598, 1.170203056]
        worst_ratio: 1.170203056
        worst_tau_s: 51.2
      selection_reason: "'white' has the lowest BIC_w = chi2_w + ln det Sigma + k ln(n) = -326.825989 among the clean candidates; runner-up 'quantization+white' at +6.863351"
      spec: white
      termination: CONVERGENCE
      usable: true
    kalman:
      states: [constant]
      continuous:
        F: [[0]]
        G: [[0]]
        Q: [[0]]
        R: 1.025989891e-06
      discrete:
        dt_s: 0.1
        Phi: [[1]]
        Qd: [[0]]
        H: [[1]]
        R: 1.025989891e-05
      steady_state: {bias_gain: 0, time_constant_s: .inf, innovation_variance: 1.025989891e-05}
  accel/y:
    units: m/s^2
    bias: {value: 0.1002145486}
    white: {density: 0.001095324908, density_stderr: 1.405958172e-05}
    classical:
      N: 0.001082292067
      N_tau_s: 0.1414213562
      conventional:
        - convention: IEEE-952 N = sqrt of the two-sided PSD (AV = N^2/tau); one-sided density is sqrt(2) N
          name: VRW
          unit: m/s/sqrt(h)
          value: 0.06493752399
        - convention: IEEE-952 N = sqrt of the two-sided PSD (AV = N^2/tau); one-sided density is sqrt(2) N
          name: noise density
          unit: ug/sqrt(Hz)
          value: 110.3630767
      method: "IEEE 952 read-off: N from the -1/2 line at tau = 1 s, B = ADEV minimum / 0.664, K from the +1/2 line at tau = 3 s"
    fit:
      candidates:
        - clean: true
          criterion: -217.5790522
          note: ""
          objective: 90.4475638
          parameters: 1
          spec: quantization
        - clean: true
          criterion: -321.4891989
          note: selected
          objective: 6.743654875
          parameters: 1
          spec: white
        - clean: true
          criterion: -262.1326426
          note: ""
          objective: 31.53290811
          parameters: 1
          spec: bias_instability
        - clean: false
          criterion: -313.0842461
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 6.894573638
          parameters: 2
          spec: gm
        - clean: true
          criterion: -265.4781083
          note: ""
          objective: 53.51809939
          parameters: 1
          spec: random_walk
        - clean: true
          criterion: -286.4026967
          note: ""
          objective: 34.79509419
          parameters: 1
          spec: rate_ramp
        - clean: false
          criterion: -313.4828314
          note: quantization.q at its lower bound (term not supported)
          objective: 6.743654873
          parameters: 2
          spec: quantization+white
        - clean: true
          criterion: -312.9976526
          note: ""
          objective: 6.391513459
          parameters: 2
          spec: white+bias_instability
        - clean: true
          criterion: -306.8470295
          note: ""
          objective: 4.025881176
          parameters: 3
          spec: white+gm
        - clean: false
          criterion: -313.4828313
          note: random_walk.density at its lower bound (term not supported)
          objective: 6.743654821
          parameters: 2
          spec: white+random_walk
        - clean: false
          criterion: -313.4828313
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 6.743654765
          parameters: 2
          spec: white+rate_ramp
        - clean: true
          criterion: -206.0984337
          note: ""
          objective: 94.47812363
          parameters: 2
          spec: quantization+rate_ramp
        - clean: false
          criterion: -254.126275
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 31.53290812
          parameters: 2
          spec: bias_instability+rate_ramp
        - clean: false
          criterion: -305.0802512
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 6.909577366
          parameters: 3
          spec: gm+rate_ramp
        - clean: false
          criterion: -257.4717362
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 53.51808395
          parameters: 2
          spec: random_walk+rate_ramp
        - clean: true
          criterion: -239.1568431
          note: ""
          objective: 59.9051564
          parameters: 2
          spec: quantization+random_walk
        - clean: false
          criterion: -254.126275
          note: random_walk.density at its lower bound (term not supported)
          objective: 31.53290813
          parameters: 2
          spec: bias_instability+random_walk
        - clean: false
          criterion: -305.077879
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 6.894575309
          parameters: 3
          spec: gm+random_walk
        - clean: false
          criterion: -304.9457839
          note: quantization.q at its lower bound (term not supported)
          objective: 6.36765021
          parameters: 3
          spec: quantization+white+bias_instability
        - clean: false
          criterion: -298.8406619
          note: bias_instability.b at its lower bound (term not supported)
          objective: 4.025881234
          parameters: 4
          spec: white+bias_instability+gm
        - clean: false
          criterion: -304.9327762
          note: random_walk.density at its lower bound (term not supported)
          objective: 6.361023548
          parameters: 3
          spec: white+bias_instability+random_walk
        - clean: false
          criterion: -304.9305196
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 6.359882495
          parameters: 3
          spec: white+bias_instability+rate_ramp
        - clean: true
          criterion: -300.2656315
          note: ""
          objective: 2.583399377
          parameters: 4
          spec: quantization+white+gm
        - clean: true
          criterion: -290.8343127
          note: ""
          objective: 4.025895038
          parameters: 5
          spec: white+gm+gm
        - clean: false
          criterion: -298.8406573
          note: random_walk.density at its lower bound (term not supported)
          objective: 4.025879333
          parameters: 4
          spec: white+gm+random_walk
        - clean: false
          criterion: -298.8406558
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 4.025878666
          parameters: 4
          spec: white+gm+rate_ramp
        - clean: false
          criterion: -305.4764636
          note: quantization.q at its lower bound (term not supported)
          objective: 6.743654492
          parameters: 3
          spec: quantization+white+random_walk
        - clean: false
          criterion: -261.3267904
          note: random_walk.density at its lower bound (term not supported)
          objective: 21.15065819
          parameters: 3
          spec: quantization+bias_instability+random_walk
        - clean: true
          criterion: -269.2851434
          note: ""
          objective: 21.40731262
          parameters: 2
          spec: quantization+bias_instability
        - clean: false
          criterion: -300.3721504
          note: random_walk.density at its lower bound (term not supported)
          objective: 2.913098771
          parameters: 4
          spec: quantization+gm+random_walk
        - clean: true
          criterion: -308.3785193
          note: ""
          objective: 2.913099503
          parameters: 3
          spec: quantization+gm
        - clean: false
          criterion: -220.4100121
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 71.96769955
          parameters: 3
          spec: quantization+random_walk+rate_ramp
      discrepancy: 0
      effective_points: 10
      iterations: 7
      message: "Parameter tolerance reached. Relative step_norm: 1.142682e-13 <= 1.000000e-10."
      method: weighted least squares of the overlapping Allan variance in linear space, weights from the EDF at the current model, iteratively re-weighted
      model_adev: [0.003463721488, 0.002449220953, 0.001731860744, 0.001224610476, 0.0008659303721, 0.0006123052381, 0.000432965186, 0.0003061526191, 0.000216482593, 0.0001530763095]
      objective: 6.743654875
      psd_fit:
        agree: true
        noise_model:
          bias:
            value: 0
          white:
            density: 0.001098712366
        parameters:
          - agree: true
            allan: 0.001095324908
            identifiable_from_psd: true
            name: white.density
            psd: 0.001098712366
            z: -0.171039442
        summary: Allan and PSD fits agree within 3.0 sigma
        termination: CONVERGENCE
        threshold_z: 3
        usable: true
      quality:
        accept_high: [1.1, 1.1, 1.1, 1.1, 1.1, 1.117641067, 1.167414561, 1.240048132, 1.349470273, 1.595543548]
        accept_low: [0.9, 0.9, 0.9, 0.9, 0.9, 0.8821862277, 0.8322735022, 0.7594775641, 0.6503387052, 0.4136514057]
        confidence: 0.95
        floor: 0.1
        inside: [true, true, true, true, true, true, true, true, true, true]
        judged: 10
        outside: 0
        ratio: [0.9934059053, 0.9828252031, 1.006737708, 1.043639405, 1.01777224, 1.050430926, 1.113632501, 1.039630831, 1.052950292, 0.9194837429]
        worst_ratio: 1.113632501
        worst_tau_s: 6.4
      selection_reason: "'white' has the lowest BIC_w = chi2_w + ln det Sigma + k ln(n) = -321.489199 among the clean candidates; runner-up 'white+bias_instability' at +8.491546"
      spec: white
      termination: CONVERGENCE
      usable: true
    kalman:
      states: [constant]
      continuous:
        F: [[0]]
        G: [[0]]
        Q: [[0]]
        R: 1.199736655e-06
      discrete:
        dt_s: 0.1
        Phi: [[1]]
        Qd: [[0]]
        H: [[1]]
        R: 1.199736655e-05
      steady_state: {bias_gain: 0, time_constant_s: .inf, innovation_variance: 1.199736655e-05}
  accel/z:
    units: m/s^2
    bias: {value: -9.807283969}
    white: {density: 0.001220098161, density_stderr: 1.567452622e-05}
    rate_ramp: {r: 6.755188696e-06, r_stderr: 3.727880887e-06}
    classical:
      B: 0.0003338907981
      B_tau_s: 25.6
      N: 0.001212942252
      N_tau_s: 0.2828427125
      conventional:
        - convention: IEEE-952 N = sqrt of the two-sided PSD (AV = N^2/tau); one-sided density is sqrt(2) N
          name: VRW
          unit: m/s/sqrt(h)
          value: 0.07277653514
        - convention: IEEE-952 N = sqrt of the two-sided PSD (AV = N^2/tau); one-sided density is sqrt(2) N
          name: noise density
          unit: ug/sqrt(Hz)
          value: 123.685688
        - convention: B = ADEV floor / 0.664
          name: bias instability
          unit: ug
          value: 34.04738601
      method: "IEEE 952 read-off: N from the -1/2 line at tau = 1 s, B = ADEV minimum / 0.664, K from the +1/2 line at tau = 3 s"
    fit:
      candidates:
        - clean: true
          criterion: -211.8437366
          note: ""
          objective: 91.42288939
          parameters: 1
          spec: quantization
        - clean: true
          criterion: -301.7463265
          note: ""
          objective: 22.11801861
          parameters: 1
          spec: white
        - clean: true
          criterion: -255.1839852
          note: ""
          objective: 35.05701266
          parameters: 1
          spec: bias_instability
        - clean: false
          criterion: -291.5226242
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 24.04882096
          parameters: 2
          spec: gm
        - clean: true
          criterion: -283.9813553
          note: ""
          objective: 31.64780097
          parameters: 1
          spec: random_walk
        - clean: true
          criterion: -281.4957107
          note: ""
          objective: 34.37499609
          parameters: 1
          spec: rate_ramp
        - clean: true
          criterion: -293.55241
          note: ""
          objective: 22.67133181
          parameters: 2
          spec: quantization+white
        - clean: true
          criterion: -300.363307
          note: ""
          objective: 14.37293825
          parameters: 2
          spec: white+bias_instability
        - clean: true
          criterion: -296.4819662
          note: ""
          objective: 8.599741707
          parameters: 3
          spec: white+gm
        - clean: true
          criterion: -304.5964292
          note: ""
          objective: 8.582932409
          parameters: 2
          spec: white+random_walk
        - clean: true
          criterion: -305.1053924
          note: selected
          objective: 7.77208057
          parameters: 2
          spec: white+rate_ramp
        - clean: true
          criterion: -232.2899335
          note: ""
          objective: 63.20108923
          parameters: 2
          spec: quantization+random_walk
        - clean: false
          criterion: -247.1261087
          note: random_walk.density at its lower bound (term not supported)
          objective: 35.06655997
          parameters: 2
          spec: bias_instability+random_walk
        - clean: false
          criterion: -293.0330241
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 12.1809543
          parameters: 3
          spec: gm+random_walk
        - clean: true
          criterion: -275.2109563
          note: ""
          objective: 32.28728472
          parameters: 2
          spec: random_walk+rate_ramp
        - clean: true
          criterion: -234.7547268
          note: ""
          objective: 62.67393992
          parameters: 2
          spec: quantization+rate_ramp
        - clean: false
          criterion: -247.1714233
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 35.05814768
          parameters: 2
          spec: bias_instability+rate_ramp
        - clean: false
          criterion: -293.524146
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 11.16636473
          parameters: 3
          spec: gm+rate_ramp
        - clean: true
          criterion: -298.047711
          note: ""
          objective: 7.205142106
          parameters: 3
          spec: quantization+white+rate_ramp
        - clean: false
          criterion: -297.0878728
          note: bias_instability.b at its lower bound (term not supported)
          objective: 7.767688149
          parameters: 3
          spec: white+bias_instability+rate_ramp
        - clean: false
          criterion: -289.0801956
          note: gauss_markov[0].sigma at its lower bound (term not supported)
          objective: 7.767192742
          parameters: 4
          spec: white+gm+rate_ramp
        - clean: false
          criterion: -297.0939195
          note: random_walk.density at its lower bound (term not supported)
          objective: 7.770031719
          parameters: 3
          spec: white+random_walk+rate_ramp
        - clean: true
          criterion: -297.5090231
          note: ""
          objective: 7.975995703
          parameters: 3
          spec: quantization+white+random_walk
        - clean: false
          criterion: -296.5921299
          note: bias_instability.b at its lower bound (term not supported)
          objective: 8.588332313
          parameters: 3
          spec: white+bias_instability+random_walk
        - clean: false
          criterion: -288.5788842
          note: gauss_markov[0].sigma at its lower bound (term not supported)
          objective: 8.571128125
          parameters: 4
          spec: white+gm+random_walk
        - clean: true
          criterion: -295.3168096
          note: ""
          objective: 10.90682661
          parameters: 3
          spec: quantization+white+bias_instability
        - clean: false
          criterion: -288.4792893
          note: bias_instability.b at its lower bound (term not supported)
          objective: 8.607664466
          parameters: 4
          spec: white+bias_instability+gm
      discrepancy: 0
      effective_points: 10
      iterations: 21
      message: "Function tolerance reached. |cost_change|/cost: 9.152801e-16 <= 1.000000e-12"
      method: weighted least squares of the overlapping Allan variance in linear space, weights from the EDF at the current model, iteratively re-weighted
      model_adev: [0.003858289188, 0.002728222595, 0.001929145525, 0.001364116566, 0.0009646025665, 0.0006822268608, 0.0004832540538, 0.0003464652698, 0.0002703754118, 0.0002981384217]
      objective: 7.77208057
      psd_fit:
        agree: true
        noise_model:
          bias:
            value: 0
          white:
            density: 0.001210916866
        parameters:
          - agree: true
            allan: 0.001220098161
            identifiable_from_psd: true
            name: white.density
            psd: 0.001210916866
            z: 0.4182126897
        summary: Allan and PSD fits agree within 3.0 sigma
        termination: CONVERGENCE
        threshold_z: 3
        usable: true
      quality:
        accept_high: [1.1, 1.1, 1.1, 1.1, 1.1, 1.117641067, 1.167414561, 1.271376389, 1.395295123, 1.595543548]
        accept_low: [0.9, 0.9, 0.9, 0.9, 0.9, 0.8821862277, 0.8322735022, 0.7281361776, 0.6050401222, 0.4136514057]
        confidence: 0.95
        floor: 0.1
        inside: [true, true, true, true, true, true, true, true, true, true]
        judged: 10
        outside: 0
        ratio: [1.008361902, 0.9923022727, 0.9959705085, 1.001534938, 0.9567387685, 1.016658761, 0.9275981621, 0.9896031906, 0.8203327464, 0.9360388746]
        worst_ratio: 0.8203327464
        worst_tau_s: 25.6
      selection_reason: "'white+rate_ramp' has the lowest BIC_w = chi2_w + ln det Sigma + k ln(n) = -305.105392 among the clean candidates; runner-up 'white+random_walk' at +0.508963"
      spec: white+rate_ramp
      termination: CONVERGENCE
      usable: true
    kalman:
      states: [constant, ramp_slope]
      continuous:
        F: [[0, 1], [0, 0]]
        G: [[0, 0], [0, 0]]
        Q: [[0, 0], [0, 0]]
        R: 1.488639523e-06
      discrete:
        dt_s: 0.1
        Phi: [[1, 0.1], [0, 1]]
        Qd: [[0, 0], [0, 0]]
        H: [[1, 0]]
        R: 1.488639523e-05
      steady_state: {bias_gain: 0, time_constant_s: .inf, innovation_variance: 1.488639523e-05}
